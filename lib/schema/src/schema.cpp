#include "rpc/schema/schema.hpp"

#include <cctype>
#include <cstring>
#include <map>

namespace rpc::schema {
namespace {

struct PrimName {
  const char* name;
  Type type;
};
constexpr PrimName kPrims[] = {{"int8_t", Type::kInt8},   {"int16_t", Type::kInt16}, {"int32_t", Type::kInt32},
                               {"int64_t", Type::kInt64}, {"byte", Type::kByte},     {"boolean", Type::kBool},
                               {"float", Type::kFloat},   {"double", Type::kDouble}, {"string", Type::kString}};

bool primitive(const std::string& s, Type& out) {
  for (const auto& p : kPrims) {
    if (s == p.name) {
      out = p.type;
      return true;
    }
  }
  return false;
}

bool is_integer(Type t) { return t == Type::kInt8 || t == Type::kInt16 || t == Type::kInt32 || t == Type::kInt64; }

// ---------------------------------------------------------------------------------------------
// Tokenizer: identifiers (with dots), numbers and punctuation; comments skipped; line numbers.
struct Token {
  std::string text;
  int line = 0;
};

std::vector<Token> tokenize(const std::string& src) {
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  while (i < src.size()) {
    const char c = src[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '/' && i + 1 < src.size() && src[i + 1] == '/') {
      while (i < src.size() && src[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < src.size() && src[i + 1] == '*') {
      i += 2;
      while (i + 1 < src.size() && !(src[i] == '*' && src[i + 1] == '/')) {
        if (src[i] == '\n') ++line;
        ++i;
      }
      i += 2;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '+') {
      std::size_t j = i;
      while (j < src.size() && (std::isalnum(static_cast<unsigned char>(src[j])) || src[j] == '_' || src[j] == '.' ||
                                src[j] == '-' || src[j] == '+')) {
        ++j;
      }
      out.push_back({src.substr(i, j - i), line});
      i = j;
    } else {
      out.push_back({std::string(1, c), line});
      ++i;
    }
  }
  return out;
}

class Parser {
 public:
  Parser(std::string file, const std::string& text) : file_(std::move(file)), toks_(tokenize(text)) {}

  void parse(std::vector<Struct>& out, std::vector<std::vector<std::string>>& pending_types) {
    std::string package;
    while (pos_ < toks_.size()) {
      const std::string t = next();
      if (t == "package") {
        package = next();
        expect(";");
      } else if (t == "struct") {
        Struct s;
        s.package = package;
        s.name = next();
        s.file = file_;
        expect("{");
        std::vector<std::string> types;
        while (peek() != "}") parse_member(s, types);
        expect("}");
        out.push_back(std::move(s));
        pending_types.push_back(std::move(types));
      } else {
        fail("expected 'package' or 'struct', got '" + t + "'");
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const int line = pos_ < toks_.size() ? toks_[pos_].line : (toks_.empty() ? 1 : toks_.back().line);
    throw SchemaError(file_ + ":" + std::to_string(line) + ": " + what);
  }
  const std::string& peek() const {
    static const std::string kEnd;
    return pos_ < toks_.size() ? toks_[pos_].text : kEnd;
  }
  std::string next() {
    if (pos_ >= toks_.size()) fail("unexpected end of file");
    return toks_[pos_++].text;
  }
  void expect(const char* what) {
    const std::string t = next();
    if (t != what) {
      --pos_;
      fail(std::string("expected '") + what + "', got '" + t + "'");
    }
  }

  void parse_member(Struct& s, std::vector<std::string>& types) {
    std::string type = next();
    if (type == "const") {
      Constant k;
      const std::string tn = next();
      if (!primitive(tn, k.type) || k.type == Type::kString) fail("constant of type '" + tn + "'");
      do {
        k.name = next();
        expect("=");
        k.value = next();
        s.constants.push_back(k);
      } while (peek() == "," && (next(), true));
      expect(";");
      return;
    }
    do {
      Member m;
      m.type_name = type;
      if (!primitive(type, m.type)) m.type = Type::kStruct;
      m.name = next();
      while (peek() == "[") {
        next();
        Dim d;
        d.text = next();
        if (std::isdigit(static_cast<unsigned char>(d.text[0]))) {
          d.size = std::stoi(d.text);
        } else {
          d.variable = true;
          for (std::size_t i = 0; i < s.members.size(); ++i) {
            if (s.members[i].name == d.text) d.member = static_cast<int>(i);
          }
          if (d.member < 0) fail("array size '" + d.text + "' of '" + m.name + "' is not an earlier member");
          const Member& sz = s.members[static_cast<std::size_t>(d.member)];
          if (!is_integer(sz.type) || !sz.dims.empty()) {
            fail("array size '" + d.text + "' of '" + m.name + "' is not an integer scalar");
          }
        }
        expect("]");
        m.dims.push_back(d);
      }
      s.members.push_back(m);
      types.push_back(m.type == Type::kStruct ? type : "");
      if (s.members.size() > static_cast<std::size_t>(kMaxMembers)) fail("more than kMaxMembers members");
    } while (peek() == "," && (next(), true));
    expect(";");
  }

  std::string file_;
  std::vector<Token> toks_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------------------------------------
// lcm-gen's hash (signed 64-bit arithmetic, as in its C source).
int64_t hash_update(int64_t v, char c) {
  return static_cast<int64_t>((static_cast<uint64_t>(v) << 8) ^ static_cast<uint64_t>(v >> 55)) + c;
}

int64_t hash_string(int64_t v, const std::string& s) {
  v = hash_update(v, static_cast<char>(s.size()));
  for (char c : s) v = hash_update(v, c);
  return v;
}

uint64_t base_hash(const Struct& s) {
  int64_t v = 0x12345678;
  for (const Member& m : s.members) {
    v = hash_string(v, m.name);
    if (m.type != Type::kStruct) v = hash_string(v, m.type_name);
    v = hash_update(v, static_cast<char>(m.dims.size()));
    for (const Dim& d : m.dims) {
      v = hash_update(v, static_cast<char>(d.variable ? 1 : 0));
      v = hash_string(v, d.text);
    }
  }
  return static_cast<uint64_t>(v);
}

uint64_t fingerprint(const Struct& s, std::vector<const Struct*>& parents) {
  for (const Struct* p : parents) {
    if (p == &s) return 0;
  }
  parents.push_back(&s);
  uint64_t h = s.base_hash;
  for (const Member& m : s.members) {
    if (m.type == Type::kStruct) h += fingerprint(*m.nested, parents);
  }
  parents.pop_back();
  return (h << 1) + ((h >> 63) & 1);
}

// ---------------------------------------------------------------------------------------------
// Validation walk.
struct Walker {
  const uint8_t* begin;
  const uint8_t* p;
  const uint8_t* end;
  Check fail(Fault f, const Member& m) const { return Check{f, m.name.c_str(), static_cast<int>(p - begin)}; }

  int64_t read_int(Type t) {
    uint64_t v = 0;
    const int n = fixed_size(t);
    for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
    p += n;
    switch (t) {
      case Type::kInt8: return static_cast<int8_t>(v);
      case Type::kInt16: return static_cast<int16_t>(v);
      case Type::kInt32: return static_cast<int32_t>(v);
      default: return static_cast<int64_t>(v);
    }
  }

  Check element(const Member& m, int depth) {
    if (m.type == Type::kString) {
      if (end - p < 4) return fail(Fault::kTruncated, m);
      const int64_t len = read_int(Type::kInt32);
      if (len < 1 || len > end - p || p[len - 1] != 0) return fail(Fault::kBadString, m);
      p += len;
      return {};
    }
    if (m.type == Type::kStruct) return walk(*m.nested, depth + 1);
    if (end - p < fixed_size(m.type)) return fail(Fault::kTruncated, m);
    p += fixed_size(m.type);
    return {};
  }

  // Elements of the dims [k, n) of member m (count values already resolved in `counts`).
  Check array(const Member& m, const int64_t* counts, std::size_t k, int depth) {
    const int64_t n = counts[k];
    if (k + 1 == m.dims.size()) {
      const int sz = fixed_size(m.type);
      if (sz > 0) {  // primitive: one bounds check for the whole row
        if (n > (end - p) / sz) return fail(Fault::kTruncated, m);
        p += n * sz;
        return {};
      }
      for (int64_t i = 0; i < n; ++i) {
        const Check c = element(m, depth);
        if (!c.ok()) return c;
      }
      return {};
    }
    for (int64_t i = 0; i < n; ++i) {
      const Check c = array(m, counts, k + 1, depth);
      if (!c.ok()) return c;
    }
    return {};
  }

  Check walk(const Struct& s, int depth) {
    if (depth > kMaxDepth) return Check{Fault::kTooDeep, s.name.c_str(), static_cast<int>(p - begin)};
    int64_t values[kMaxMembers];
    for (std::size_t i = 0; i < s.members.size(); ++i) {
      const Member& m = s.members[i];
      if (m.dims.empty()) {
        if (is_integer(m.type)) {
          if (end - p < fixed_size(m.type)) return fail(Fault::kTruncated, m);
          values[i] = read_int(m.type);
          continue;
        }
        const Check c = element(m, depth);
        if (!c.ok()) return c;
        continue;
      }
      int64_t counts[8];
      if (m.dims.size() > 8) return fail(Fault::kTooDeep, m);
      for (std::size_t k = 0; k < m.dims.size(); ++k) {
        const Dim& d = m.dims[k];
        counts[k] = d.variable ? values[d.member] : d.size;
        if (counts[k] < 0) return fail(Fault::kNegativeCount, m);
      }
      const Check c = array(m, counts, 0, depth);
      if (!c.ok()) return c;
    }
    return {};
  }
};

}  // namespace

int fixed_size(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kByte:
    case Type::kBool: return 1;
    case Type::kInt16: return 2;
    case Type::kInt32:
    case Type::kFloat: return 4;
    case Type::kInt64:
    case Type::kDouble: return 8;
    default: return 0;
  }
}

const char* to_string(Type t) {
  for (const auto& p : kPrims) {
    if (p.type == t) return p.name;
  }
  return "struct";
}

const char* to_string(Fault f) {
  switch (f) {
    case Fault::kOk: return "ok";
    case Fault::kTruncated: return "truncated";
    case Fault::kFingerprint: return "wrong fingerprint";
    case Fault::kNegativeCount: return "negative array count";
    case Fault::kBadString: return "bad string";
    case Fault::kTrailing: return "trailing bytes";
    case Fault::kTooDeep: return "nested too deep";
  }
  return "?";
}

Registry Registry::parse(const std::vector<std::pair<std::string, std::string>>& files) {
  Registry r;
  std::vector<std::vector<std::string>> types;
  for (const auto& [name, text] : files) Parser(name, text).parse(r.structs_, types);
  // Resolve struct members (package-qualified or in the same package).
  for (std::size_t i = 0; i < r.structs_.size(); ++i) {
    Struct& s = r.structs_[i];
    for (std::size_t j = 0; j < s.members.size(); ++j) {
      Member& m = s.members[j];
      if (m.type != Type::kStruct) continue;
      const std::string& t = types[i][j];
      const Struct* hit = r.find(t.find('.') == std::string::npos ? s.package + "." + t : t);
      if (hit == nullptr) throw SchemaError(s.file + ": " + s.name + "." + m.name + ": unknown type '" + t + "'");
      m.nested = hit;
      m.type_name = hit->full_name();
    }
  }
  for (Struct& s : r.structs_) s.base_hash = base_hash(s);
  for (Struct& s : r.structs_) {
    std::vector<const Struct*> parents;
    s.fingerprint = static_cast<int64_t>(fingerprint(s, parents));
  }
  return r;
}

const Struct* Registry::find(const std::string& name) const {
  for (const Struct& s : structs_) {
    if (s.full_name() == name || s.name == name) return &s;
  }
  return nullptr;
}

const Struct* Registry::by_fingerprint(int64_t fp) const {
  for (const Struct& s : structs_) {
    if (s.fingerprint == fp) return &s;
  }
  return nullptr;
}

int64_t read_fingerprint(const uint8_t* data, int size) {
  if (size < 8) return 0;
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | data[i];
  return static_cast<int64_t>(v);
}

Check validate(const Struct& s, const uint8_t* data, int size, bool with_fingerprint) {
  Walker w{data, data, data + (size > 0 ? size : 0)};
  if (with_fingerprint) {
    if (size < 8) return Check{Fault::kTruncated, "(fingerprint)", 0};
    if (read_fingerprint(data, size) != s.fingerprint) return Check{Fault::kFingerprint, "(fingerprint)", 0};
    w.p += 8;
  }
  Check c = w.walk(s, 0);
  if (c.ok() && w.p != w.end) c = Check{Fault::kTrailing, "(end)", static_cast<int>(w.p - w.begin)};
  return c;
}

}  // namespace rpc::schema
