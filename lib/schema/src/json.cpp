#include "rpc/schema/json.hpp"

#include <cmath>
#include <cstring>

namespace rpc::schema {
namespace {

using json = Json;

struct Reader {
  const uint8_t* p;
  int size;
  int at = 0;
  uint64_t be(int n) {
    if (at + n > size) throw SchemaError("encoding ends inside a field");
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | p[at + i];
    at += n;
    return v;
  }
};

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json read_scalar(Reader& r, const Member& m);

json read_struct(Reader& r, const Struct& s);

json read_dims(Reader& r, const Member& m, const std::vector<int64_t>& sizes, std::size_t d) {
  if (d == m.dims.size()) return read_scalar(r, m);
  json a = json::array();
  for (int64_t i = 0; i < sizes[d]; ++i) a.push_back(read_dims(r, m, sizes, d + 1));
  return a;
}

json read_scalar(Reader& r, const Member& m) {
  switch (m.type) {
    case Type::kInt8: return static_cast<int8_t>(r.be(1));
    case Type::kByte: return static_cast<uint8_t>(r.be(1));
    case Type::kBool: return r.be(1) != 0;
    case Type::kInt16: return static_cast<int16_t>(r.be(2));
    case Type::kInt32: return static_cast<int32_t>(r.be(4));
    case Type::kInt64: return static_cast<int64_t>(r.be(8));
    case Type::kFloat: {
      const auto u = static_cast<uint32_t>(r.be(4));
      float f;
      std::memcpy(&f, &u, 4);
      return finite_or_null(f);
    }
    case Type::kDouble: {
      const uint64_t u = r.be(8);
      double d;
      std::memcpy(&d, &u, 8);
      return finite_or_null(d);
    }
    case Type::kString: {
      const auto n = static_cast<int32_t>(r.be(4));
      if (n < 1 || r.at + n > r.size) throw SchemaError("bad string");
      std::string s(reinterpret_cast<const char*>(r.p + r.at), static_cast<std::size_t>(n - 1));
      r.at += n;
      return s;
    }
    case Type::kStruct: return read_struct(r, *m.nested);
  }
  return nullptr;
}

json read_struct(Reader& r, const Struct& s) {
  json o = json::object();
  std::vector<int64_t> ints(s.members.size(), 0);
  for (std::size_t i = 0; i < s.members.size(); ++i) {
    const Member& m = s.members[i];
    if (m.dims.empty()) {
      json v = read_scalar(r, m);
      if (v.is_number_integer()) ints[i] = v.get<int64_t>();
      o[m.name] = std::move(v);
      continue;
    }
    std::vector<int64_t> sizes;
    for (const Dim& d : m.dims) sizes.push_back(d.variable ? ints[static_cast<std::size_t>(d.member)] : d.size);
    o[m.name] = read_dims(r, m, sizes, 0);
  }
  return o;
}

json scalar_schema(const Member& m) {
  switch (m.type) {
    case Type::kInt8:
    case Type::kInt16:
    case Type::kInt32:
    case Type::kInt64:
    case Type::kByte: return {{"type", "integer"}};
    case Type::kBool: return {{"type", "boolean"}};
    case Type::kFloat:
    case Type::kDouble: return {{"type", json::array({"number", "null"})}};
    case Type::kString: return {{"type", "string"}};
    case Type::kStruct: return json_schema(*m.nested);
  }
  return json::object();
}

}  // namespace

json to_json(const Struct& s, const uint8_t* data, int size, bool with_fingerprint) {
  const Check c = validate(s, data, size, with_fingerprint);
  if (!c.ok()) {
    throw SchemaError(s.full_name() + ": " + to_string(c.fault) + " at '" + c.member + "' (byte " +
                      std::to_string(c.offset) + ")");
  }
  Reader r{data, size, with_fingerprint ? 8 : 0};
  return read_struct(r, s);
}

json json_schema(const Struct& s) {
  json props = json::object();
  json required = json::array();
  for (const Member& m : s.members) {
    json t = scalar_schema(m);
    for (auto d = m.dims.rbegin(); d != m.dims.rend(); ++d) {
      json a = {{"type", "array"}, {"items", t}};
      if (!d->variable) {
        a["minItems"] = d->size;
        a["maxItems"] = d->size;
      } else {
        a["description"] = "size: " + d->text;
      }
      t = std::move(a);
    }
    props[m.name] = std::move(t);
    required.push_back(m.name);
  }
  json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                 {"title", s.full_name()},
                 {"type", "object"},
                 {"properties", props},
                 {"required", required}};
  if (!s.constants.empty()) {
    json consts = json::object();
    for (const Constant& k : s.constants) consts[k.name] = k.value;
    schema["description"] = "constants: " + consts.dump();
  }
  return schema;
}

std::vector<double> numbers_at(const json& message, const std::string& path) {
  const json* node = &message;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw SchemaError("'" + path + "': unclosed [");
      const std::string idx = path.substr(i + 1, close - i - 1);
      char* end = nullptr;
      const long k = std::strtol(idx.c_str(), &end, 10);
      if (idx.empty() || *end != '\0' || !node->is_array() || k < 0 || static_cast<std::size_t>(k) >= node->size())
        throw SchemaError("'" + path + "': no element [" + idx + "]");
      node = &(*node)[static_cast<std::size_t>(k)];
      i = close + 1;
      continue;
    }
    std::size_t j = i;
    while (j < path.size() && path[j] != '.' && path[j] != '[') ++j;
    const std::string key = path.substr(i, j - i);
    if (!node->is_object() || !node->contains(key)) throw SchemaError("'" + path + "': no member '" + key + "'");
    node = &(*node)[key];
    i = j;
  }
  std::vector<double> out;
  auto collect = [&](const json& n, auto&& self) -> void {
    if (n.is_number()) {
      out.push_back(n.get<double>());
    } else if (n.is_boolean()) {
      out.push_back(n.get<bool>() ? 1.0 : 0.0);
    } else if (n.is_null()) {
      out.push_back(std::nan(""));
    } else if (n.is_array() || n.is_object()) {
      for (const auto& c : n) self(c, self);
    }
  };
  collect(*node, collect);
  if (out.empty()) throw SchemaError("'" + path + "': not a number (a string?)");
  return out;
}

}  // namespace rpc::schema
