// Journal records: [magic u32][kind u8][job u64][length u64][payload][crc32 u32],
// the crc over kind, job, length and payload. A record that is short, fails
// its checksum or holds a value out of range is dropped and counted, and
// reading resumes at the next record magic; what follows the last intact
// record is the torn tail of a kill.
// Payloads are encoded and decoded by one visitor over the fields of
// journal_fields.hpp; the header record starts with the layout version
// those fields give, then the build id; a journal of another layout is
// refused.
#include "tailsweep/jobs/journal.hpp"

#include "journal_fields.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include <zlib.h>

#include "tailsweep/engine/result_version.hpp"
#include "tailsweep/jobs/build.hpp"

namespace tailsweep::jobs {
namespace {

constexpr std::uint32_t kFileMagic = 0x324a5354;    // "TSJ2": the header carries the layout version
constexpr std::uint32_t kOldFileMagic = 0x314a5354; // "TSJ1": before layout versions
constexpr std::uint32_t kRecordMagic = 0x31525354;  // "TSR1"
enum Kind : std::uint8_t { kHeader = 0, kColumn = 1, kTransition = 2 };

/// Appends plain values, vectors and strings to a byte buffer.
struct Bytes {
  std::string data;  // a string: GCC 12 mis-warns on growing small byte vectors
  void put_raw(const void* p, std::size_t n) { data.append(static_cast<const char*>(p), n); }
  template <class T>
  void put(const T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_raw(&x, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    for (const T& x : v) put(x);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    put_raw(s.data(), s.size());
  }
};

/// Reads what Bytes wrote; throws on a short buffer.
struct Reader {
  const unsigned char* p;
  const unsigned char* end;
  template <class T>
  T get() {
    if (static_cast<std::size_t>(end - p) < sizeof(T)) throw std::runtime_error("journal record too short");
    T x;
    std::memcpy(&x, p, sizeof(T));
    p += sizeof(T);
    return x;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(end - p) / sizeof(T)) throw std::runtime_error("journal record too short");
    std::vector<T> v(n);
    for (auto& x : v) x = get<T>();
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(end - p)) throw std::runtime_error("journal record too short");
    std::string s(reinterpret_cast<const char*>(p), n);
    p += n;
    return s;
  }
};

constexpr const char* kRerun = "resume it with the build that wrote it, or rerun the spec with tailsweep run";

std::uint32_t checksum(std::uint8_t kind, std::uint64_t job, std::uint64_t length, const unsigned char* payload) {
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, &kind, 1);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(&job), sizeof job);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(&length), sizeof length);
  crc = crc32(crc, payload, static_cast<uInt>(length));
  return static_cast<std::uint32_t>(crc);
}

/// strerror, with a full disk spelt as users search for it.
std::string reason(int e) { return e == ENOSPC ? "no space left on device" : std::strerror(e); }

void write_all(int fd, const char* data, std::size_t n, const std::string& path) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) throw std::runtime_error("cannot write the journal '" + path + "': " + reason(errno));
    data += w;
    n -= static_cast<std::size_t>(w);
  }
}

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

/// Writes each visited field: vectors and strings length-prefixed, bools as
/// one byte, the rest (numbers, enums, states) as their bytes.
struct Encoder {
  Bytes& out;
  template <class T>
  void operator()(const char*, const T& x) {
    if constexpr (IsVector<T>::value) out.put_vector(x);
    else if constexpr (std::is_same_v<T, std::string>) out.put_string(x);
    else if constexpr (std::is_same_v<T, bool>) out.put<std::uint8_t>(x ? 1 : 0);
    else out.put(x);
  }
};

/// Reads what Encoder wrote; throws on a short record or an enumeration
/// value out of range.
struct Decoder {
  Reader& in;
  template <class T>
  void operator()(const char* name, T& x) {
    if constexpr (IsVector<T>::value) {
      x = in.get_vector<typename T::value_type>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      x = in.get_string();
    } else if constexpr (std::is_same_v<T, bool>) {
      x = in.get<std::uint8_t>() != 0;
    } else {
      x = in.get<T>();
      if constexpr (NamedEnum<T>)
        if (static_cast<std::size_t>(x) >= enum_count<T>)
          throw std::runtime_error(std::string("journal record: ") + name + " out of range");
    }
  }
};

/// Describes each visited field by name and encoded size, for the layout.
struct Describer {
  std::string& text;
  template <class T>
  void operator()(const char* name, const T&) {
    text += name;
    if constexpr (IsVector<T>::value) text += ":v" + std::to_string(sizeof(typename T::value_type));
    else if constexpr (std::is_same_v<T, std::string>) text += ":s";
    else text += ":" + std::to_string(sizeof(T));
    text += ';';
  }
};

template <class Record>
std::string encode(const Record& r) {
  Bytes b;
  internal::visit_fields(r, Encoder{b});
  return b.data;
}

template <class Record>
Record decode(Reader& in) {
  Record r{};
  internal::visit_fields(r, Decoder{in});
  return r;
}

/// Throws (the record is dropped) unless a decoded transition is consistent:
/// trajectory arrays of one length, as many elevon as thrust commands.
void check_transition(const outputs::TransitionCase& c) {
  const engine::Trajectory& t = c.result.trajectory;
  for (std::size_t n : {t.state.size(), t.thrust_cmd.size(), t.elevon_cmd.size(), t.thrust.size(), t.elevon.size(),
                        t.thrust_limit.size(), t.alpha_in.size(), t.alpha_out.size(), t.airspeed.size()})
    if (n != t.time.size()) throw std::runtime_error("journal record: trajectory arrays of unequal length");
  if (c.result.commands.elevon.size() != c.result.commands.thrust.size() || c.result.iterations < 0 ||
      c.result.evaluations < 0)
    throw std::runtime_error("journal record: inconsistent transition");
}

/// The next record magic at or after `from` (`end` if none).
const unsigned char* next_record(const unsigned char* from, const unsigned char* end) {
  unsigned char magic[4];
  std::memcpy(magic, &kRecordMagic, 4);
  for (const unsigned char* p = from; end - p >= 4; ++p)
    if (std::memcmp(p, magic, 4) == 0) return p;
  return end;
}

/// The job identity that ends a column or transition record.
void put_id(Bytes& b, const JobId& id) {
  b.put(id.hi);
  b.put(id.lo);
}
JobId get_id(Reader& in) {
  JobId id;
  id.hi = in.get<std::uint64_t>();
  id.lo = in.get<std::uint64_t>();
  return id;
}

/// A column record's payload, all of it; throws std::runtime_error if damaged.
void read_column(Reader& record, JobId& id, JournalColumn& c) {
  const auto n = record.get<std::uint64_t>();
  if (n == 0 || n > static_cast<std::uint64_t>(record.end - record.p)) throw std::runtime_error("journal record: bad column");
  c.points.resize(n);
  for (engine::TrimPoint& p : c.points) internal::visit_fields(p, Decoder{record});
  c.message = record.get_string();
  id = get_id(record);
  if (record.p != record.end) throw std::runtime_error("journal record: trailing bytes");
}

/// A transition record's payload, all of it; throws std::runtime_error if damaged.
void read_transition(Reader& record, JobId& id, outputs::TransitionCase& c) {
  c = decode<outputs::TransitionCase>(record);
  id = get_id(record);
  if (record.p != record.end) throw std::runtime_error("journal record: trailing bytes");
  check_transition(c);
}

/// Stores one intact record in `out` (`header`: whether the header was
/// read; `foreign_layout` set by a header of another layout). Throws
/// std::runtime_error for content out of range.
void store_record(std::uint8_t kind, std::uint64_t job, Reader record, bool& header,
                  std::optional<std::uint32_t>& foreign_layout, JournalContents& out) {
  if (kind == kHeader && !header) {
    if (const auto layout = record.get<std::uint32_t>(); layout != journal_layout_version()) {
      foreign_layout = layout;
      return;
    }
    out.build_id = record.get_string();
    out.spec_source = record.get_string();
    out.spec_resolved = record.get_string();
    out.result_version = record.get<std::uint32_t>();
    out.shard.index = record.get<std::uint32_t>();
    out.shard.count = record.get<std::uint32_t>();
    if (out.shard.count == 0 || out.shard.index >= out.shard.count) throw std::runtime_error("journal header: bad shard");
    header = true;
  } else if (kind == kColumn && header) {
    JobId id;
    JournalColumn c;
    read_column(record, id, c);
    out.columns[job] = std::move(c);
    out.ids[job] = id;
  } else if (kind == kTransition && header) {
    JobId id;
    outputs::TransitionCase c;
    read_transition(record, id, c);
    out.transitions[job] = std::move(c);
    out.ids[job] = id;
  } else {
    throw std::runtime_error("journal record of unknown kind " + std::to_string(kind));
  }
}

/// Parses `bytes`; returns the offset after the last intact record.
std::uint64_t parse_bytes(const std::vector<unsigned char>& bytes, const std::string& path, JournalContents& out) {
  Reader in{bytes.data(), bytes.data() + bytes.size()};
  const std::uint32_t magic = bytes.size() < 4 ? 0 : in.get<std::uint32_t>();
  if (magic == kOldFileMagic)
    throw std::runtime_error("'" + path + "' was written by an older tailsweep (journal without a layout version); " +
                             kRerun);
  if (magic != kFileMagic) throw std::runtime_error("'" + path + "' is not a tailsweep journal");
  std::uint64_t valid = 4;
  bool header = false;
  std::optional<std::uint32_t> foreign_layout;
  while (in.p < in.end && !foreign_layout) {
    const unsigned char* start = in.p;
    try {
      if (in.get<std::uint32_t>() != kRecordMagic) throw std::runtime_error("no record magic");
      const auto kind = in.get<std::uint8_t>();
      const auto job = in.get<std::uint64_t>();
      const auto length = in.get<std::uint64_t>();
      if (length > static_cast<std::uint64_t>(in.end - in.p) || static_cast<std::uint64_t>(in.end - in.p) - length < 4)
        throw std::runtime_error("record runs past the end");
      const unsigned char* payload = in.p;
      in.p += length;
      if (in.get<std::uint32_t>() != checksum(kind, job, length, payload)) throw std::runtime_error("checksum");
      valid = static_cast<std::uint64_t>(in.p - bytes.data());  // intact, if perhaps not meaningful
      try {
        store_record(kind, job, Reader{payload, payload + length}, header, foreign_layout, out);
      } catch (const std::runtime_error&) {
        ++out.dropped_records;  // checksum right, content wrong
      }
    } catch (const std::runtime_error&) {
      // Damaged: skip to the next record; none after it means a torn tail.
      in.p = next_record(start + 1, in.end);
      if (in.p != in.end) ++out.dropped_records;
    }
  }
  if (foreign_layout) {
    char text[96];
    std::snprintf(text, sizeof text, "record layout %08x, and this build reads layout %08x", *foreign_layout,
                  journal_layout_version());
    throw std::runtime_error("'" + path + "' was written by another tailsweep build (" + text + "); " + kRerun);
  }
  if (!header) throw std::runtime_error("'" + path + "' has no intact header: the run died before it started");
  out.discarded_bytes = bytes.size() - valid;
  return valid;
}

std::vector<unsigned char> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open journal '" + path + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

std::uint32_t journal_layout_version() {
  static const std::uint32_t version = [] {
    std::string text;
    const engine::TrimPoint point{};
    const outputs::TransitionCase transition{};
    internal::visit_fields(point, Describer{text});
    internal::visit_fields(transition, Describer{text});
    text += "job_id:16;header:layout;build_id:s;spec_source:s;spec_resolved:s;result_version:4;shard:8;";
    return static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(text.data()),
                                            static_cast<uInt>(text.size())));
  }();
  return version;
}

Journal::Journal(const std::string& path, const std::string& spec_source, const std::string& spec_resolved,
                 Shard shard)
    : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create journal '" + path + "': " + std::strerror(errno));
  const std::uint32_t magic = kFileMagic;
  write_all(fd_, reinterpret_cast<const char*>(&magic), sizeof magic, path_);
  Bytes header;
  header.put(journal_layout_version());
  header.put_string(build_id());
  header.put_string(spec_source);
  header.put_string(spec_resolved);
  header.put(engine::kResultVersion);
  header.put(shard.index);
  header.put(shard.count);
  append(kHeader, 0, header.data);
  sync();
}

Journal::Journal(const std::string& path) : path_(path) {
  JournalContents ignored;
  const std::uint64_t valid = parse_bytes(slurp(path), path, ignored);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open journal '" + path + "': " + std::strerror(errno));
  if (::ftruncate(fd_, static_cast<off_t>(valid)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0)
    throw std::runtime_error("cannot cut the torn tail of journal '" + path + "': " + std::strerror(errno));
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(std::uint8_t kind, std::uint64_t job, const std::string& payload) {
  Bytes r;
  r.put(kRecordMagic);
  r.put(kind);
  r.put(job);
  r.put<std::uint64_t>(payload.size());
  r.put_raw(payload.data(), payload.size());
  r.put(checksum(kind, job, payload.size(), reinterpret_cast<const unsigned char*>(payload.data())));
  const std::lock_guard lock(mutex_);
  write_all(fd_, r.data.data(), r.data.size(), path_);  // one write: the record is whole or torn at the end
}

std::string encode_column_record(const JobId& id, std::span<const engine::TrimPoint> column,
                                 const std::string& message) {
  Bytes b;
  b.put<std::uint64_t>(column.size());
  for (const engine::TrimPoint& p : column) internal::visit_fields(p, Encoder{b});
  b.put_string(message);
  put_id(b, id);
  return std::move(b.data);
}

std::string encode_transition_record(const JobId& id, const outputs::TransitionCase& c) {
  Bytes b{encode(c)};
  put_id(b, id);
  return std::move(b.data);
}

void decode_column_record(std::string_view payload, JobId& id, JournalColumn& column) {
  Reader in{reinterpret_cast<const unsigned char*>(payload.data()),
            reinterpret_cast<const unsigned char*>(payload.data()) + payload.size()};
  read_column(in, id, column);
}

void decode_transition_record(std::string_view payload, JobId& id, outputs::TransitionCase& transition) {
  Reader in{reinterpret_cast<const unsigned char*>(payload.data()),
            reinterpret_cast<const unsigned char*>(payload.data()) + payload.size()};
  read_transition(in, id, transition);
}

void Journal::append_column(std::uint64_t job, const JobId& id, std::span<const engine::TrimPoint> column,
                            const std::string& message) {
  append(kColumn, job, encode_column_record(id, column, message));
}

void Journal::append_transition(std::uint64_t job, const JobId& id, const outputs::TransitionCase& c) {
  append(kTransition, job, encode_transition_record(id, c));
}

void Journal::sync() {
  const std::lock_guard lock(mutex_);
  if (::fdatasync(fd_) != 0) throw std::runtime_error("cannot sync the journal '" + path_ + "' to disk: " + reason(errno));
}

JournalContents Journal::read(const std::string& path) {
  JournalContents c;
  parse_bytes(slurp(path), path, c);
  return c;
}

JournalContents Journal::parse(const std::vector<unsigned char>& bytes, const std::string& name) {
  JournalContents c;
  parse_bytes(bytes, name, c);
  return c;
}

}  // namespace tailsweep::jobs
