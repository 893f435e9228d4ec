#pragma once
// Where the shared data lives: a flag, then HLSM_SHARED, then ../shared; where the
// shipped models live.

#include <filesystem>
#include <string>

namespace hlsm {

// The shared directory (holding alfred/ and ai2thor/). `flag` wins when non-empty.
// Does not check that it exists; see require_directory.
std::filesystem::path shared_directory(const std::string& flag = "");

// The ALFRED data directory. `data_flag` may name either the ALFRED directory itself
// (holding json_2.1.0/, splits/, layouts/) or the shared directory above it.
std::filesystem::path alfred_directory(const std::string& data_flag = "");

// Where the project's shipped models are: HLSM_MODELS, else the source tree's models/
// (compiled in).
std::filesystem::path models_directory();

// Throws DataError naming the directory and what it was needed for if it is missing.
void require_directory(const std::filesystem::path& dir, const std::string& what);

// Reads a whole file; throws DataError naming the file if it cannot be read.
std::string read_file(const std::filesystem::path& path);

// Writes `contents` to a temporary file beside `path` and renames it into place, so a
// reader never sees a half-written file.
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

}  // namespace hlsm
