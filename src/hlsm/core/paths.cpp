#include "hlsm/core/paths.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "hlsm/core/error.h"

namespace hlsm {

namespace fs = std::filesystem;

fs::path shared_directory(const std::string& flag) {
  if (!flag.empty()) {
    return fs::path(flag);
  }
  if (const char* env = std::getenv("HLSM_SHARED"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  return fs::path("..") / "shared";
}

fs::path models_directory() {
  if (const char* env = std::getenv("HLSM_MODELS"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  return fs::path(HLSM_MODELS_DIR);
}

fs::path alfred_directory(const std::string& data_flag) {
  fs::path base = shared_directory(data_flag);
  // Accept the ALFRED directory itself as well as the shared directory above it.
  if (fs::exists(base / "json_2.1.0") || fs::exists(base / "splits")) {
    return base;
  }
  return base / "alfred";
}

void require_directory(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw DataError(
        dir.string(), "",
        "directory not found (needed for " + what + "; pass --data DIR or set HLSM_SHARED)");
  }
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw DataError(path.string(), "", std::string("cannot open: ") + std::strerror(errno));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    throw DataError(path.string(), "", "read failed");
  }
  return buffer.str();
}

void write_file_atomically(const fs::path& path, const std::string& contents) {
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path());
  }
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw DataError(tmp.string(), "", std::string("cannot create: ") + std::strerror(errno));
    }
    out << contents;
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp);
      throw DataError(path.string(), "", "write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp);
    throw DataError(path.string(), "", "cannot rename into place: " + ec.message());
  }
}

}  // namespace hlsm
