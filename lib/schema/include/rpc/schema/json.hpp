// Messages as JSON, from the schema alone (no hand-written case per type): what the MCAP export
// (`./rpc log2mcap`), `./rpc plot`, the Foxglove bridge and the viewer use.
//   - to_json(): a validated encoding -> {"member": value, ...}; arrays as JSON arrays (nested
//     for several dimensions), byte arrays as integers, nested structs as objects; non-finite
//     floats become null (JSON has no NaN).
//   - json_schema(): a JSON Schema (draft 2020-12) of a struct: integer / number (or null) /
//     boolean / string / array (fixed sizes as minItems = maxItems) / object, constants listed.
// Tools only (allocates, throws SchemaError on an encoding validate() refuses).
#pragma once

#include <nlohmann/json.hpp>

#include "rpc/schema/schema.hpp"

namespace rpc::schema {

/// JSON objects keep the members in schema order.
using Json = nlohmann::ordered_json;

Json to_json(const Struct& s, const uint8_t* data, int size, bool with_fingerprint = true);
Json json_schema(const Struct& s);

/// A numeric field of a message by path: "q[3]", "base_pos[2]", "foot_wrench[1][2]",
/// "nested.member[0]"; all the numbers under it when it names an array or struct (in order).
/// Throws SchemaError naming the path when it does not exist.
std::vector<double> numbers_at(const Json& message, const std::string& path);

}  // namespace rpc::schema
