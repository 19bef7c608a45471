#include "common/saif.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <istream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

namespace mppi::saif {

namespace {

constexpr std::uint64_t kNoEnd = std::numeric_limits<std::uint64_t>::max();

// Whitespace-separated tokens of a stream, read in large chunks (a paper trace is 300 MB).
// A token's view lives until the next call.
class Tokens {
 public:
  explicit Tokens(std::istream& in) : in_(in), buf_(1 << 20) {}
  bool next(std::string_view& tok) {
    for (;;) {
      while (pos_ < len_ && std::isspace(static_cast<unsigned char>(buf_[pos_]))) ++pos_;
      if (pos_ < len_) {
        std::size_t end = pos_;
        while (end < len_ && !std::isspace(static_cast<unsigned char>(buf_[end]))) ++end;
        if (end < len_ || eof_) {
          tok = std::string_view(buf_.data() + pos_, end - pos_);
          pos_ = end;
          return true;
        }
      } else if (eof_) {
        return false;
      }
      refill();  // a token cut by the chunk's end, or nothing left in the chunk
    }
  }
 private:
  void refill() {
    const std::size_t keep = len_ - pos_;
    if (keep == buf_.size()) buf_.resize(buf_.size() * 2);  // one token longer than the buffer
    std::memmove(buf_.data(), buf_.data() + pos_, keep);
    pos_ = 0;
    len_ = keep;
    in_.read(buf_.data() + len_, static_cast<std::streamsize>(buf_.size() - len_));
    len_ += static_cast<std::size_t>(in_.gcount());
    if (!in_) eof_ = true;
  }
  std::istream& in_;
  std::vector<char> buf_;
  std::size_t pos_ = 0, len_ = 0;
  bool eof_ = false;
};

struct StrHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

struct IdInfo {
  std::size_t first = 0;  // bits[first] is the leftmost (most significant) bit of the value
  unsigned width = 1;
};

// "1ps" / "1 ps" / "10ns" -> ("1 ps", 1e-12).
std::pair<std::string, double> parse_timescale(const std::string& text) {
  std::string digits, unit;
  for (char c : text) {
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
    else if (std::isalpha(static_cast<unsigned char>(c))) unit += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  static const std::pair<const char*, double> units[] = {{"s", 1}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9},
                                                         {"ps", 1e-12}, {"fs", 1e-15}};
  for (const auto& [u, sec] : units)
    if (unit == u && !digits.empty()) return {digits + " " + unit, std::stod(digits) * sec};
  throw std::runtime_error("unsupported $timescale '" + text + "'");
}

// "[33:0]" -> (33, 0); "[3]" -> (3, 3). False when not a range.
bool parse_range(std::string_view r, long& msb, long& lsb) {
  if (r.size() < 3 || r.front() != '[' || r.back() != ']') return false;
  const std::string s(r.substr(1, r.size() - 2));
  const auto colon = s.find(':');
  try {
    if (colon == std::string::npos) {
      msb = lsb = std::stol(s);
    } else {
      msb = std::stol(s.substr(0, colon));
      lsb = std::stol(s.substr(colon + 1));
    }
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

class Reader {
 public:
  Reader(std::istream& in, const Window& w) : tok_(in), window_(w) {}

  Activity run() {
    header();
    if (window_.begin && window_.end && *window_.end <= *window_.begin)
      throw std::invalid_argument("activity window " + std::to_string(*window_.begin) + ".." +
                                  std::to_string(*window_.end) + " is empty");
    // Without a window, it opens at the first timestamp (set there) and closes at the last.
    begin_ = window_.begin.value_or(kNoEnd);
    end_ = window_.end.value_or(kNoEnd);
    val_.assign(a_.bits.size(), 'x');
    since_.assign(a_.bits.size(), 0);
    changes();
    if (!window_.begin) begin_ = first_time_.value_or(0);
    if (!window_.end) {
      end_ = std::max(now_, begin_);
      for (std::size_t b : toggled_now_) --a_.bits[b].tc;  // at the last timestamp: outside [begin, end)
    }
    if (end_ <= begin_)
      throw std::invalid_argument("activity window " + std::to_string(begin_) + ".." + std::to_string(end_) +
                                  " is empty");
    for (std::size_t b = 0; b < a_.bits.size(); ++b) account(b, end_);
    a_.begin = begin_;
    a_.end = end_;
    return std::move(a_);
  }

 private:
  // Skips to the $end closing the current section; returns the tokens in between, joined by ' '.
  std::string section() {
    std::string text;
    std::string_view t;
    while (tok_.next(t) && t != "$end") {
      if (!text.empty()) text.push_back(' ');
      text.append(t);
    }
    return text;
  }

  void header() {
    std::vector<Instance*> scope;
    std::string_view t;
    bool done = false;
    while (!done && tok_.next(t)) {
      if (t == "$timescale") {
        a_.timescale = parse_timescale(section()).first;
      } else if (t == "$scope") {
        std::string_view kind, name;
        if (!tok_.next(kind) || !tok_.next(name)) throw std::runtime_error("truncated $scope");
        Instance inst{std::string(name), {}, {}};
        std::vector<Instance>& siblings = scope.empty() ? a_.tops : scope.back()->children;
        siblings.push_back(std::move(inst));
        scope.push_back(&siblings.back());
        section();
      } else if (t == "$upscope") {
        if (!scope.empty()) scope.pop_back();
        section();
      } else if (t == "$var") {
        var(scope.empty() ? nullptr : scope.back());
      } else if (t == "$enddefinitions") {
        section();
        done = true;
      } else if (!t.empty() && t.front() == '$') {
        section();  // $date, $version, $comment, ...
      }
    }
    if (!done) throw std::runtime_error("not a VCD file (no $enddefinitions)");
  }

  void var(Instance* inst) {
    std::vector<std::string> f;
    std::string_view t;
    while (tok_.next(t) && t != "$end") f.emplace_back(t);
    if (f.size() < 4) throw std::runtime_error("malformed $var");
    const std::string& type = f[0];
    if (type == "real" || type == "realtime" || type == "event" || type == "string") return;  // no bits
    const unsigned width = static_cast<unsigned>(std::stoul(f[1]));
    if (width == 0) return;
    const std::string& code = f[2];
    std::string name = f[3];
    long msb = static_cast<long>(width) - 1, lsb = 0;
    bool ranged = false;
    if (f.size() >= 5) {
      std::string r;
      for (std::size_t i = 4; i < f.size(); ++i) r += f[i];
      ranged = parse_range(r, msb, lsb);
    } else if (width > 1) {  // "name[7:0]" in one token
      const auto br = name.rfind('[');
      if (br != std::string::npos && br > 0 && parse_range(std::string_view(name).substr(br), msb, lsb) &&
          static_cast<unsigned long>(std::labs(msb - lsb) + 1) == width) {
        name.resize(br);
        ranged = true;
      }
    }
    if (width > 1 && static_cast<unsigned long>(std::labs(msb - lsb) + 1) != width) {
      msb = static_cast<long>(width) - 1;  // a range that does not match the width: [w-1:0]
      lsb = 0;
    }
    auto it = ids_.find(code);
    if (it == ids_.end()) {
      it = ids_.emplace(code, IdInfo{a_.bits.size(), width}).first;
      a_.bits.resize(a_.bits.size() + width);
    }
    if (!inst) return;  // a variable outside every scope: counted, not named
    const IdInfo& id = it->second;
    const unsigned n = std::min(width, id.width);
    for (unsigned k = 0; k < n; ++k) {
      std::string net = name;
      if (ranged || width > 1) {
        net.push_back('[');
        net.append(std::to_string(msb >= lsb ? msb - static_cast<long>(k) : msb + static_cast<long>(k)));
        net.push_back(']');
      }
      // Bits are stored left to right; an alias narrower than the first declaration takes its low bits.
      inst->nets.push_back({std::move(net), id.first + (id.width - n) + k});
    }
    a_.nets += n;
  }

  void account(std::size_t b, std::uint64_t until) {
    const std::uint64_t from = std::max(since_[b], begin_), to = std::min(until, end_);
    if (to > from) {
      BitActivity& s = a_.bits[b];
      const std::uint64_t d = to - from;
      if (val_[b] == '0') s.t0 += d;
      else if (val_[b] == '1') s.t1 += d;
      else s.tx += d;
    }
    since_[b] = std::max(since_[b], until);
  }

  void set(std::size_t b, char v) {
    if (v == 'X' || v == 'z' || v == 'Z') v = 'x';
    if (v != '0' && v != '1') v = 'x';
    const char old = val_[b];
    if (v == old) return;
    account(b, now_);
    if (now_ >= begin_ && now_ < end_ && old != 'x' && v != 'x') {
      ++a_.bits[b].tc;
      toggled_now_.push_back(b);
    }
    val_[b] = v;
  }

  const IdInfo& lookup(std::string_view code) {
    const auto it = ids_.find(code);
    if (it == ids_.end())
      throw std::runtime_error("value change for undeclared identifier code '" + std::string(code) + "'");
    return it->second;
  }

  void changes() {
    std::string_view t;
    std::string value;
    while (tok_.next(t)) {
      const char c = t.front();
      if (c == '#') {
        const std::uint64_t time = std::stoull(std::string(t.substr(1)));
        if (time > now_) toggled_now_.clear();
        now_ = std::max(now_, time);
        if (!first_time_) {
          first_time_ = time;
          if (!window_.begin) begin_ = time;
        }
      } else if (c == 'b' || c == 'B') {
        value.assign(t.substr(1));
        std::string_view code;
        if (!tok_.next(code)) throw std::runtime_error("truncated vector value change");
        const IdInfo& id = lookup(code);
        // Shorter values extend left with 0, or with X/Z when their leftmost bit is X/Z.
        const char pad = (!value.empty() && (value[0] == 'x' || value[0] == 'X' || value[0] == 'z' || value[0] == 'Z'))
                             ? 'x' : '0';
        const std::size_t w = id.width, n = value.size();
        for (std::size_t k = 0; k < w; ++k) {
          const char v = k + n >= w ? value[k + n - w] : pad;
          set(id.first + k, v);
        }
      } else if (c == 'r' || c == 'R') {
        std::string_view code;
        tok_.next(code);  // real values carry no bits
      } else if (c == '$') {
        if (t == "$comment") section();  // $dumpvars, $end, $dumpall, ...: the values inside count
      } else if (c == '0' || c == '1' || c == 'x' || c == 'X' || c == 'z' || c == 'Z') {
        const IdInfo& id = lookup(t.substr(1));
        for (unsigned k = 0; k < id.width; ++k) set(id.first + k, k + 1 == id.width ? c : (c == '1' ? '0' : c));
      } else {
        throw std::runtime_error("unexpected VCD token '" + std::string(t.substr(0, 40)) + "'");
      }
    }
  }

  Tokens tok_;
  Window window_;
  Activity a_;
  std::unordered_map<std::string, IdInfo, StrHash, std::equal_to<>> ids_;
  std::vector<char> val_;
  std::vector<std::uint64_t> since_;
  std::vector<std::size_t> toggled_now_;  // bits that toggled at the current timestamp
  std::uint64_t begin_ = 0, end_ = kNoEnd, now_ = 0;
  std::optional<std::uint64_t> first_time_;
};

void write_instance(std::ostringstream& s, const Instance& inst, const Activity& a, int depth) {
  const std::string ind(static_cast<std::size_t>(depth) * 2, ' ');
  s << ind << "(INSTANCE " << escape_identifier(inst.name) << "\n";
  if (!inst.nets.empty()) {
    s << ind << "  (NET\n";
    for (const Net& n : inst.nets) {
      const BitActivity& b = a.bits[n.bit];
      s << ind << "    (" << escape_identifier(n.name) << " (T0 " << b.t0 << ") (T1 " << b.t1 << ") (TX " << b.tx
        << ") (TC " << b.tc << ") (IG 0))\n";
    }
    s << ind << "  )\n";
  }
  for (const Instance& c : inst.children) write_instance(s, c, a, depth + 1);
  s << ind << ")\n";
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += (c == '"' || c == '\\') ? '_' : c;
  return out + "\"";
}

}  // namespace

Activity read_vcd(std::istream& in, const Window& window) { return Reader(in, window).run(); }

Activity read_vcd_file(const std::string& path, const Window& window) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the VCD");
  try {
    return read_vcd(in, window);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

double vcd_timescale_seconds(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the VCD");
  Tokens tok(in);
  std::string_view t;
  while (tok.next(t)) {
    if (t == "$timescale") {
      std::string text;
      while (tok.next(t) && t != "$end") text += std::string(t);
      return parse_timescale(text).second;
    }
    if (t == "$enddefinitions") break;
  }
  return 1e-12;  // IEEE 1364: no $timescale, 1 ps is what simulators assume here (Verilator's default)
}

std::string escape_identifier(const std::string& name) {
  std::string out;
  out.reserve(name.size() + 4);
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) out += '\\';
    out += c;
  }
  return out;
}

std::string write_saif(const Activity& a, const Header& h) {
  std::string design = h.design;
  if (design.empty() && !a.tops.empty())
    design = a.tops.front().children.empty() ? a.tops.front().name : a.tops.front().children.front().name;
  std::string date = h.date;
  if (date.empty()) {
    const std::time_t now = std::time(nullptr);
    char buf[64];
    std::tm tm{};
    localtime_r(&now, &tm);
    std::strftime(buf, sizeof buf, "%a %b %d %H:%M:%S %Y", &tm);
    date = buf;
  }
  std::ostringstream s;
  s << "(SAIFILE\n"
    << "(SAIFVERSION \"2.0\")\n"
    << "(DIRECTION \"backward\")\n"
    << "(DESIGN " << quoted(design) << ")\n"
    << "(DATE " << quoted(date) << ")\n"
    << "(VENDOR " << quoted(h.vendor) << ")\n"
    << "(PROGRAM_NAME " << quoted(h.program) << ")\n"
    << "(VERSION " << quoted(h.version) << ")\n"
    << "(DIVIDER / )\n"
    << "(TIMESCALE " << a.timescale << ")\n"
    << "(DURATION " << a.duration() << ")\n";
  for (const Instance& t : a.tops) write_instance(s, t, a, 0);
  s << ")\n";
  return s.str();
}

}  // namespace mppi::saif
