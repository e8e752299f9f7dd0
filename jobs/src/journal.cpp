// Journal records: [magic u32][kind u8][job u64][length u64][payload][crc32 u32],
// the crc over kind, job, length and payload. Reading stops at the first
// record that is short or fails its checksum: that is where a kill -9 cut.
#include "tailsweep/jobs/journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <type_traits>

#include <zlib.h>

namespace tailsweep::jobs {
namespace {

constexpr std::uint32_t kFileMagic = 0x314a5354;    // "TSJ1"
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

std::uint32_t checksum(std::uint8_t kind, std::uint64_t job, std::uint64_t length, const unsigned char* payload) {
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, &kind, 1);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(&job), sizeof job);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(&length), sizeof length);
  crc = crc32(crc, payload, static_cast<uInt>(length));
  return static_cast<std::uint32_t>(crc);
}

void write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) throw std::runtime_error(std::string("journal write failed: ") + std::strerror(errno));
    data += w;
    n -= static_cast<std::size_t>(w);
  }
}

std::string encode_transition(const outputs::TransitionCase& c) {
  Bytes b;
  const engine::TransitionResult& r = c.result;
  b.put<std::uint64_t>(c.design);
  b.put(c.objective);
  b.put(c.actuator);
  b.put(c.initial);
  b.put(c.target_value);
  b.put(r.status);
  b.put_string(r.message);
  b.put(r.target);
  for (double x : {r.final_time, r.final_error, r.dh_final, r.dh_max_loss, r.alpha_in_max, r.alpha_out_max, r.q_max,
                   r.final_accel, r.final_pitch_accel, r.optimality, r.objective_value, r.wall_s})
    b.put(x);
  b.put<std::int32_t>(r.starts_tried);
  b.put(r.best_start);
  b.put<std::uint8_t>(r.feasible);
  b.put<std::uint8_t>(r.tail_first);
  b.put<std::int32_t>(r.iterations);
  b.put<std::int32_t>(r.evaluations);
  b.put_vector(r.commands.elevon);
  b.put_vector(r.commands.thrust);
  b.put(r.commands.final_time);
  const engine::Trajectory& t = r.trajectory;
  b.put_vector(t.time);
  b.put_vector(t.state);
  for (const auto* v : {&t.thrust_cmd, &t.elevon_cmd, &t.thrust, &t.elevon, &t.thrust_limit, &t.alpha_in,
                        &t.alpha_out, &t.airspeed})
    b.put_vector(*v);
  return b.data;
}

outputs::TransitionCase decode_transition(Reader& in) {
  outputs::TransitionCase c;
  engine::TransitionResult& r = c.result;
  c.design = in.get<std::uint64_t>();
  c.objective = in.get<engine::Objective>();
  c.actuator = in.get<model::ActuatorMode>();
  c.initial = in.get<model::State<double>>();
  c.target_value = in.get<double>();
  r.status = in.get<engine::TransitionStatus>();
  r.message = in.get_string();
  r.target = in.get<model::State<double>>();
  for (double* x : {&r.final_time, &r.final_error, &r.dh_final, &r.dh_max_loss, &r.alpha_in_max, &r.alpha_out_max,
                    &r.q_max, &r.final_accel, &r.final_pitch_accel, &r.optimality, &r.objective_value, &r.wall_s})
    *x = in.get<double>();
  r.starts_tried = in.get<std::int32_t>();
  r.best_start = in.get<engine::StartKind>();
  r.feasible = in.get<std::uint8_t>() != 0;
  r.tail_first = in.get<std::uint8_t>() != 0;
  r.iterations = in.get<std::int32_t>();
  r.evaluations = in.get<std::int32_t>();
  r.commands.elevon = in.get_vector<double>();
  r.commands.thrust = in.get_vector<double>();
  r.commands.final_time = in.get<double>();
  engine::Trajectory& t = r.trajectory;
  t.time = in.get_vector<double>();
  t.state = in.get_vector<model::State<double>>();
  for (auto* v : {&t.thrust_cmd, &t.elevon_cmd, &t.thrust, &t.elevon, &t.thrust_limit, &t.alpha_in, &t.alpha_out,
                  &t.airspeed})
    *v = in.get_vector<double>();
  return c;
}

/// Parses `bytes`; returns the offset after the last valid record.
std::uint64_t parse(const std::vector<unsigned char>& bytes, const std::string& path, JournalContents& out) {
  Reader in{bytes.data(), bytes.data() + bytes.size()};
  if (bytes.size() < 4 || in.get<std::uint32_t>() != kFileMagic)
    throw std::runtime_error("'" + path + "' is not a tailsweep journal");
  std::uint64_t valid = 4;
  bool header = false;
  while (in.p < in.end) {
    const unsigned char* start = in.p;
    try {
      if (in.get<std::uint32_t>() != kRecordMagic) break;
      const auto kind = in.get<std::uint8_t>();
      const auto job = in.get<std::uint64_t>();
      const auto length = in.get<std::uint64_t>();
      if (length > static_cast<std::uint64_t>(in.end - in.p) || static_cast<std::uint64_t>(in.end - in.p) - length < 4)
        break;
      const unsigned char* payload = in.p;
      in.p += length;
      if (in.get<std::uint32_t>() != checksum(kind, job, length, payload)) break;
      Reader record{payload, payload + length};
      if (kind == kHeader) {
        out.spec_source = record.get_string();
        out.spec_resolved = record.get_string();
        header = true;
      } else if (kind == kColumn) {
        JournalColumn& c = out.columns[job];
        c.points = record.get_vector<engine::TrimPoint>();
        c.message = record.get_string();
      } else if (kind == kTransition) {
        out.transitions[job] = decode_transition(record);
      } else {
        break;
      }
      valid = static_cast<std::uint64_t>(in.p - bytes.data());
    } catch (const std::runtime_error&) {
      in.p = start;
      break;
    }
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

Journal::Journal(const std::string& path, const std::string& spec_source, const std::string& spec_resolved) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create journal '" + path + "': " + std::strerror(errno));
  const std::uint32_t magic = kFileMagic;
  write_all(fd_, reinterpret_cast<const char*>(&magic), sizeof magic);
  Bytes header;
  header.put_string(spec_source);
  header.put_string(spec_resolved);
  append(kHeader, 0, header.data);
  sync();
}

Journal::Journal(const std::string& path) {
  JournalContents ignored;
  const std::uint64_t valid = parse(slurp(path), path, ignored);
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
  write_all(fd_, r.data.data(), r.data.size());  // one write: the record is whole or torn at the end
}

void Journal::append_column(std::uint64_t job, std::span<const engine::TrimPoint> column, const std::string& message) {
  Bytes b;
  b.put_vector(std::vector<engine::TrimPoint>(column.begin(), column.end()));
  b.put_string(message);
  append(kColumn, job, b.data);
}

void Journal::append_transition(std::uint64_t job, const outputs::TransitionCase& c) {
  append(kTransition, job, encode_transition(c));
}

void Journal::sync() {
  const std::lock_guard lock(mutex_);
  ::fdatasync(fd_);
}

JournalContents Journal::read(const std::string& path) {
  JournalContents c;
  parse(slurp(path), path, c);
  return c;
}

}  // namespace tailsweep::jobs
