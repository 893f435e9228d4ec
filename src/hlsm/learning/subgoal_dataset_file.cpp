// The subgoal dataset's file: little-endian, bounds-checked on reading.
//   header:  "HLSMSGDS", u32 format version, str stamp, u64 limit, u64 trajectories,
//            u64 skipped, u64 example count, u64 chunk count
//   chunk:   one trajectory's examples, zlib-compressed (its maps differ little from one
//            subgoal to the next): u32 examples, u32 raw bytes, u32 compressed bytes, data
//   example: str trajectory, u16 subgoal index, i32 low action, u8 type, i16 argument
//            class, i16 inventory class, u16 history length + (u8 type, i16 class) each,
//            map, u32 mask voxels + u16 index each
//   map:     u32 voxels + (u16 index, u8 occupied, u8 classes + (u8 class, f32 value)
//            each) each, u32 observed runs + u16 length each
//   str:     u16 length + bytes

#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

#include <zlib.h>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/learning/subgoal_dataset.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the file is written as in memory");

namespace hlsm {

namespace {

constexpr char kMagic[8] = {'H', 'L', 'S', 'M', 'S', 'G', 'D', 'S'};

class Writer {
 public:
  template <typename T>
  void put(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint16_t>(s.size()));
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}

  template <typename T>
  T get(const std::string& field) {
    need(sizeof(T), field);
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string get_bytes(std::size_t n, const std::string& field) {
    need(n, field);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::string get_string(const std::string& field) {
    const auto n = get<std::uint16_t>(field);
    need(n, field);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  // A count of items of at least `item_bytes` each, checked against what is left.
  std::size_t get_count32(const std::string& field, std::size_t item_bytes) {
    const auto n = get<std::uint32_t>(field);
    need(static_cast<std::size_t>(n) * item_bytes, field);
    return n;
  }
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw DataError(file_, field, problem);
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n, const std::string& field) const {
    if (bytes_.size() - at_ < n) {
      fail(field, "truncated: " + std::to_string(n) + " bytes needed at offset " +
                      std::to_string(at_) + ", " + std::to_string(bytes_.size() - at_) + " left");
    }
  }

  const std::string& bytes_;
  std::string file_;
  std::size_t at_ = 0;
};

void put_map(const SparseVoxelMap& m, Writer* w) {
  w->put(static_cast<std::uint32_t>(m.voxels.size()));
  for (std::size_t i = 0; i < m.voxels.size(); ++i) {
    w->put(m.voxels[i]);
    w->put(m.occupied[i]);
    w->put(static_cast<std::uint8_t>(m.offsets[i + 1] - m.offsets[i]));
    for (std::uint32_t k = m.offsets[i]; k < m.offsets[i + 1]; ++k) {
      w->put(m.classes[k]);
      w->put(m.values[k]);
    }
  }
  w->put(static_cast<std::uint32_t>(m.observed_runs.size()));
  for (const std::uint16_t run : m.observed_runs) {
    w->put(run);
  }
}

void put_example(const SubgoalExample& e, Writer* w) {
  w->put_string(e.trajectory);
  w->put(static_cast<std::uint16_t>(e.subgoal_index));
  w->put(static_cast<std::int32_t>(e.low_action));
  w->put(static_cast<std::uint8_t>(e.type));
  w->put(static_cast<std::int16_t>(e.argument_class));
  w->put(static_cast<std::int16_t>(e.inventory_class));
  w->put(static_cast<std::uint16_t>(e.history_types.size()));
  for (std::size_t i = 0; i < e.history_types.size(); ++i) {
    w->put(static_cast<std::uint8_t>(e.history_types[i]));
    w->put(static_cast<std::int16_t>(e.history_classes[i]));
  }
  put_map(e.map, w);
  w->put(static_cast<std::uint32_t>(e.argument_voxels.size()));
  for (const std::uint16_t v : e.argument_voxels) {
    w->put(v);
  }
}

// A voxel index, ascending after `previous` (-1: the first).
std::uint16_t get_voxel(Reader* r, const std::string& field, int previous) {
  const auto v = r->get<std::uint16_t>(field);
  if (v >= kNumVoxels || static_cast<int>(v) <= previous) {
    r->fail(field, "voxel index " + std::to_string(v) + " out of range or not ascending");
  }
  return v;
}

SparseVoxelMap get_map(Reader* r, const std::string& field) {
  SparseVoxelMap m;
  const std::size_t n = r->get_count32(field + ".voxels", 4);
  m.offsets.push_back(0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = field + ".voxels[" + std::to_string(i) + "]";
    m.voxels.push_back(get_voxel(r, at + ".index", i > 0 ? m.voxels.back() : -1));
    m.occupied.push_back(r->get<std::uint8_t>(at + ".occupied"));
    const auto classes = r->get<std::uint8_t>(at + ".classes");
    for (int k = 0; k < classes; ++k) {
      const auto c = r->get<std::uint8_t>(at + ".class");
      if (c >= kNumClasses || (k > 0 && c <= m.classes.back())) {
        r->fail(at + ".class", "class " + std::to_string(c) + " out of range or not ascending");
      }
      m.classes.push_back(c);
      m.values.push_back(r->get<float>(at + ".value"));
    }
    m.offsets.push_back(static_cast<std::uint32_t>(m.classes.size()));
  }
  const std::size_t runs = r->get_count32(field + ".observed_runs", 2);
  std::size_t total = 0;
  for (std::size_t i = 0; i < runs; ++i) {
    m.observed_runs.push_back(r->get<std::uint16_t>(field + ".observed_runs"));
    total += m.observed_runs.back();
  }
  if (total != kNumVoxels) {
    r->fail(field + ".observed_runs",
            "runs cover " + std::to_string(total) + " voxels, not " + std::to_string(kNumVoxels));
  }
  return m;
}

SubgoalType get_type(Reader* r, const std::string& field) {
  const auto t = r->get<std::uint8_t>(field);
  if (t >= kNumSubgoalTypes) {
    r->fail(field, "subgoal type " + std::to_string(t) + " out of range");
  }
  return static_cast<SubgoalType>(t);
}

int get_class(Reader* r, const std::string& field) {
  const auto c = r->get<std::int16_t>(field);
  if (c < -1 || c >= kNumClasses) {
    r->fail(field, "class " + std::to_string(c) + " out of range");
  }
  return c;
}

SubgoalExample get_example(Reader* r, const std::string& field) {
  SubgoalExample e;
  e.trajectory = r->get_string(field + ".trajectory");
  e.subgoal_index = r->get<std::uint16_t>(field + ".subgoal_index");
  e.low_action = r->get<std::int32_t>(field + ".low_action");
  e.type = get_type(r, field + ".type");
  e.argument_class = get_class(r, field + ".argument_class");
  e.inventory_class = get_class(r, field + ".inventory_class");
  const auto history = r->get<std::uint16_t>(field + ".history");
  for (int i = 0; i < history; ++i) {
    e.history_types.push_back(get_type(r, field + ".history.type"));
    e.history_classes.push_back(get_class(r, field + ".history.class"));
  }
  e.map = get_map(r, field + ".map");
  const std::size_t mask = r->get_count32(field + ".argument_voxels", 2);
  for (std::size_t i = 0; i < mask; ++i) {
    e.argument_voxels.push_back(
        get_voxel(r, field + ".argument_voxels", i > 0 ? e.argument_voxels.back() : -1));
  }
  return e;
}

std::string compress_chunk(const std::string& raw) {
  uLongf size = compressBound(raw.size());
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 6) != Z_OK) {
    throw Error("zlib failed to compress a subgoal dataset chunk");
  }
  out.resize(size);
  return out;
}

// The next chunk's examples, decompressed and decoded, appended to `out`.
void get_chunk(Reader* r, const std::string& file, std::size_t first,
               std::vector<SubgoalExample>* out) {
  const std::string field = "examples[" + std::to_string(first) + "]";
  const auto n = r->get<std::uint32_t>(field + ".chunk.examples");
  const auto raw_size = r->get<std::uint32_t>(field + ".chunk.raw_bytes");
  const auto size = r->get<std::uint32_t>(field + ".chunk.compressed_bytes");
  const std::string compressed = r->get_bytes(size, field + ".chunk.data");
  std::string raw(raw_size, '\0');
  uLongf got = raw_size;
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &got,
                 reinterpret_cast<const Bytef*>(compressed.data()), size) != Z_OK ||
      got != raw_size) {
    r->fail(field + ".chunk.data", "corrupt zlib data");
  }
  Reader chunk(raw, file);
  for (std::uint32_t i = 0; i < n; ++i) {
    out->push_back(get_example(&chunk, "examples[" + std::to_string(first + i) + "]"));
  }
  if (!chunk.done()) {
    chunk.fail(field + ".chunk", "trailing bytes after the chunk's last example");
  }
}

}  // namespace

std::string encode_subgoal_dataset(const SubgoalDataset& dataset) {
  // One chunk per run of examples of the same trajectory.
  std::vector<std::pair<std::size_t, std::size_t>> chunks;
  for (std::size_t i = 0; i < dataset.examples.size(); ++i) {
    if (i == 0 || dataset.examples[i].trajectory != dataset.examples[i - 1].trajectory) {
      chunks.emplace_back(i, i);
    }
    chunks.back().second = i + 1;
  }
  Writer w;
  for (const char c : kMagic) {
    w.put(c);
  }
  w.put(static_cast<std::uint32_t>(kSubgoalFileFormat));
  w.put_string(dataset.stamp);
  w.put(static_cast<std::uint64_t>(dataset.limit));
  w.put(static_cast<std::uint64_t>(dataset.trajectories));
  w.put(static_cast<std::uint64_t>(dataset.skipped));
  w.put(static_cast<std::uint64_t>(dataset.examples.size()));
  w.put(static_cast<std::uint64_t>(chunks.size()));
  std::string out = w.take();
  for (const auto& [begin, end] : chunks) {
    Writer chunk;
    for (std::size_t i = begin; i < end; ++i) {
      put_example(dataset.examples[i], &chunk);
    }
    const std::string raw = chunk.take();
    const std::string compressed = compress_chunk(raw);
    Writer head;
    head.put(static_cast<std::uint32_t>(end - begin));
    head.put(static_cast<std::uint32_t>(raw.size()));
    head.put(static_cast<std::uint32_t>(compressed.size()));
    out += head.take();
    out += compressed;
  }
  return out;
}

namespace {

// The header into `d` (no examples); `examples` and `chunks` are the counts it announces.
void get_header(Reader* r, std::size_t file_size, const std::string& expected_stamp,
                SubgoalDataset* d, std::uint64_t* examples, std::uint64_t* chunks) {
  for (const char c : kMagic) {
    if (r->get<char>("magic") != c) {
      r->fail("magic", "not a subgoal dataset (no HLSMSGDS magic)");
    }
  }
  const auto format = r->get<std::uint32_t>("format_version");
  if (format != kSubgoalFileFormat) {
    r->fail("format_version", "format " + std::to_string(format) + ", this build reads " +
                                  std::to_string(kSubgoalFileFormat));
  }
  d->stamp = r->get_string("stamp");
  if (!expected_stamp.empty() && d->stamp != expected_stamp) {
    r->fail("stamp", "stale: built for inputs " + d->stamp + ", the inputs now are " +
                         expected_stamp + " (rebuild it)");
  }
  d->limit = r->get<std::uint64_t>("limit");
  d->trajectories = r->get<std::uint64_t>("trajectories");
  d->skipped = r->get<std::uint64_t>("skipped");
  *examples = r->get<std::uint64_t>("examples");
  *chunks = r->get<std::uint64_t>("chunks");
  if (*chunks > file_size) {
    r->fail("chunks", "count " + std::to_string(*chunks) + " exceeds the file's size");
  }
}

}  // namespace

struct SubgoalDatasetStream::Impl {
  std::unique_ptr<std::string> bytes;  // on the heap: the reader refers to it
  std::string file;
  std::unique_ptr<Reader> reader;
  SubgoalDataset header;
  std::uint64_t examples = 0;
  std::uint64_t chunks = 0;
  std::uint64_t chunks_read = 0;
  std::size_t examples_read = 0;
};

SubgoalDatasetStream::SubgoalDatasetStream(std::string bytes, const std::string& file,
                                           const std::string& expected_stamp)
    : impl_(std::make_unique<Impl>()) {
  impl_->bytes = std::make_unique<std::string>(std::move(bytes));
  impl_->file = file;
  impl_->reader = std::make_unique<Reader>(*impl_->bytes, file);
  get_header(impl_->reader.get(), impl_->bytes->size(), expected_stamp, &impl_->header,
             &impl_->examples, &impl_->chunks);
}

SubgoalDatasetStream::~SubgoalDatasetStream() = default;
SubgoalDatasetStream::SubgoalDatasetStream(SubgoalDatasetStream&&) noexcept = default;

SubgoalDatasetStream SubgoalDatasetStream::open(const std::filesystem::path& path,
                                                const std::string& expected_stamp) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw DataError(path.string(), "", "cannot open the subgoal dataset");
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return SubgoalDatasetStream(std::move(bytes).str(), path.string(), expected_stamp);
}

const SubgoalDataset& SubgoalDatasetStream::header() const {
  return impl_->header;
}

bool SubgoalDatasetStream::next(std::vector<SubgoalExample>* out) {
  out->clear();
  Impl& s = *impl_;
  if (s.chunks_read == s.chunks) {
    if (s.examples_read != s.examples) {
      s.reader->fail("examples", "the header counts " + std::to_string(s.examples) +
                                     " examples, the chunks hold " +
                                     std::to_string(s.examples_read));
    }
    if (!s.reader->done()) {
      s.reader->fail("chunks", "trailing bytes after the last chunk");
    }
    return false;
  }
  get_chunk(s.reader.get(), s.file, s.examples_read, out);
  ++s.chunks_read;
  s.examples_read += out->size();
  return true;
}

namespace {

SubgoalDataset read_all(SubgoalDatasetStream* stream) {
  SubgoalDataset d = stream->header();
  std::vector<SubgoalExample> chunk;
  while (stream->next(&chunk)) {
    d.examples.insert(d.examples.end(), std::make_move_iterator(chunk.begin()),
                      std::make_move_iterator(chunk.end()));
  }
  return d;
}

}  // namespace

SubgoalDataset decode_subgoal_dataset(const std::string& bytes, const std::string& file,
                                      const std::string& expected_stamp) {
  SubgoalDatasetStream stream(bytes, file, expected_stamp);
  return read_all(&stream);
}

void write_subgoal_dataset(const std::filesystem::path& path, const SubgoalDataset& dataset) {
  std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, encode_subgoal_dataset(dataset));
}

SubgoalDataset read_subgoal_dataset(const std::filesystem::path& path,
                                    const std::string& expected_stamp) {
  SubgoalDatasetStream stream = SubgoalDatasetStream::open(path, expected_stamp);
  return read_all(&stream);
}

}  // namespace hlsm
