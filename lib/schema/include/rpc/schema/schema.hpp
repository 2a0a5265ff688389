// The LCM message set as data: every struct of lcmtypes/*.lcm parsed into a Registry (members,
// primitive types, array dimensions, constants) with the fingerprint lcm-gen computes, so that
// tools can walk any message without a hand-written case per type:
//   - validate(): checks that a datagram is a well-formed encoding of a struct BEFORE the
//     generated decode() runs (fingerprint, every array count >= 0 and within the datagram, every
//     string length >= 1 and NUL-terminated, no trailing bytes). lcm-gen's C++ decode trusts the
//     counts: a negative count reaches std::vector::resize and throws, a huge one allocates
//     gigabytes. After validate() says kOk, decode() cannot throw or over-allocate.
//   - the viewer, the Foxglove bridge and the MCAP exporter turn messages into JSON from it.
//
// Fingerprints follow lcm-gen: base = hash over (member name, primitive type name, number of
// dimensions, each dimension's mode and size text), nested structs add their fingerprints,
// then a one-bit rotation (checked against every generated type in tests/schema).
// Registry::builtin() holds the rpc package, parsed from the .lcm text embedded at build time.
// Real-time safety: validate() neither allocates nor throws; parsing does both (start-up only).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rpc::schema {

enum class Type : uint8_t { kInt8, kInt16, kInt32, kInt64, kByte, kBool, kFloat, kDouble, kString, kStruct };

/// Encoded size of a primitive type [bytes]; 0 for string and struct (variable).
int fixed_size(Type t);
const char* to_string(Type t);  ///< the LCM spelling: "int16_t", "double", ...

struct Struct;

struct Dim {
  bool variable = false;  ///< size given by an integer member of the same struct
  int size = 0;           ///< constant size (variable == false)
  int member = -1;        ///< index of the size member (variable == true)
  std::string text;       ///< as written ("3" or "num_joints")
};

struct Member {
  std::string name;
  Type type = Type::kInt8;
  std::string type_name;          ///< as written (struct names package-qualified after parsing)
  const Struct* nested = nullptr; ///< type == kStruct
  std::vector<Dim> dims;          ///< empty: a scalar
};

struct Constant {
  std::string name;
  Type type = Type::kInt8;
  std::string value;  ///< as written
};

struct Struct {
  std::string package, name;
  std::string full_name() const { return package.empty() ? name : package + "." + name; }
  std::vector<Member> members;
  std::vector<Constant> constants;
  std::string file;                ///< where it was defined
  uint64_t base_hash = 0;          ///< lcm-gen's hash of this struct's own members
  int64_t fingerprint = 0;         ///< the 8 bytes that start an encoded message (big-endian)
};

/// Largest number of members of one struct that validate() supports.
constexpr int kMaxMembers = 64;
/// Deepest nesting validate() follows.
constexpr int kMaxDepth = 16;

class SchemaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Registry {
 public:
  /// Parses LCM type definitions: (file name, text) pairs. Throws SchemaError
  /// "<file>:<line>: <what>" for a syntax error, an unknown type, a size member that is not an
  /// earlier integer member, or more than kMaxMembers members.
  static Registry parse(const std::vector<std::pair<std::string, std::string>>& files);
  /// The rpc message set of this build (lcmtypes/*.lcm).
  static const Registry& builtin();

  const std::vector<Struct>& structs() const { return structs_; }
  /// By "rpc.sensors_t" or "sensors_t" (nullptr when unknown).
  const Struct* find(const std::string& name) const;
  const Struct* by_fingerprint(int64_t fingerprint) const;

  Registry(Registry&&) = default;
  Registry& operator=(Registry&&) = default;
  Registry(const Registry&) = delete;

 private:
  Registry() = default;
  std::vector<Struct> structs_;  ///< stable addresses: never resized after parse()
};

enum class Fault : uint8_t {
  kOk,
  kTruncated,      ///< the datagram ends inside a field
  kFingerprint,    ///< the first 8 bytes name another type
  kNegativeCount,  ///< an array size member is negative
  kBadString,      ///< a string length < 1, beyond the datagram, or without its NUL
  kTrailing,       ///< bytes left after the last field
  kTooDeep,        ///< nesting beyond kMaxDepth
};
const char* to_string(Fault f);

struct Check {
  Fault fault = Fault::kOk;
  const char* member = "";  ///< name of the member where it failed (points into the Registry)
  int offset = 0;           ///< byte offset in the datagram
  bool ok() const { return fault == Fault::kOk; }
};

/// Checks `data[0, size)` as an encoded `s` (with its 8-byte fingerprint when
/// `with_fingerprint`). No allocation, no exception.
Check validate(const Struct& s, const uint8_t* data, int size, bool with_fingerprint = true);

/// Reads a big-endian fingerprint (the first 8 bytes); 0 when size < 8.
int64_t read_fingerprint(const uint8_t* data, int size);

}  // namespace rpc::schema
