// The numbers of a KML or GPX file checked in its own text before GDAL reads the path: GDAL's
// drivers read a coordinate "abc" as 0, a missing altitude as 0 and "nan" as NaN, so a bad value
// would be silently replaced, never refused. Here every number is held to MissionReader's rules,
// with the element it is in.

#include <cpl_error.h>
#include <cpl_minixml.h>

#include <cstring>
#include <memory>
#include <string_view>

#include "format_io.hpp"
#include "mission_reader.hpp"

namespace columba::mission {

namespace {

struct XmlDeleter {
  void operator()(CPLXMLNode* node) const { CPLDestroyXMLNode(node); }
};
using Xml = std::unique_ptr<CPLXMLNode, XmlDeleter>;

Xml parse_xml(const MissionReader& reader, const std::string& text) {
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  Xml root(CPLParseXMLString(text.c_str()));
  const std::string reason = CPLGetLastErrorMsg();
  CPLPopErrorHandler();
  if (!root || text.size() != std::strlen(text.c_str()))
    reader.fail("the whole file", "not XML" + (reason.empty() ? "" : ": " + reason));
  return root;
}

// An element's name without its namespace prefix ("kml:coordinates" is "coordinates").
std::string_view local_name(const CPLXMLNode& node) {
  const std::string_view name = node.pszValue;
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

std::string text_of(const CPLXMLNode& element) {
  std::string text;
  for (const CPLXMLNode* c = element.psChild; c != nullptr; c = c->psNext)
    if (c->eType == CXT_Text) text += c->pszValue;
  return text;
}

const CPLXMLNode* child_named(const CPLXMLNode& element, std::string_view name,
                              CPLXMLNodeType type) {
  for (const CPLXMLNode* c = element.psChild; c != nullptr; c = c->psNext)
    if (c->eType == type && local_name(*c) == name) return c;
  return nullptr;
}

// Calls visit(element, in_line_string) on every element of the tree, in document order.
template <class Visit>
void each_element(const CPLXMLNode* node, bool in_line_string, const Visit& visit) {
  for (; node != nullptr; node = node->psNext) {
    if (node->eType != CXT_Element) continue;
    visit(*node, in_line_string);
    each_element(node->psChild, in_line_string || local_name(*node) == "LineString", visit);
  }
}

// KML's <coordinates>: tuples "longitude,latitude[,altitude]" between white space. The path
// (a LineString) needs all three.
void check_kml_tuples(const MissionReader& reader, const std::string& text, const std::string& item,
                      bool path) {
  std::size_t point = 0;
  for (std::size_t at = text.find_first_not_of(" \t\r\n"); at != std::string::npos;
       at = text.find_first_not_of(" \t\r\n", at), ++point) {
    const std::size_t end = std::min(text.find_first_of(" \t\r\n", at), text.size());
    const std::string_view tuple = std::string_view(text).substr(at, end - at);
    const std::string where = item + ", point " + std::to_string(point);
    static constexpr const char* kNames[] = {"longitude", "latitude", "altitude"};
    std::size_t count = 0;
    for (std::size_t from = 0; from <= tuple.size(); ++count) {
      const std::size_t comma = std::min(tuple.find(',', from), tuple.size());
      if (count == 3) reader.fail(where, "more than three values in '" + std::string(tuple) + "'");
      reader.number(tuple.substr(from, comma - from), where, kNames[count]);
      from = comma + 1;
    }
    if (count < 2 || (path && count < 3))
      reader.fail(where, std::string(path ? "the path's points are longitude,latitude,altitude"
                                          : "a point is longitude,latitude[,altitude]") +
                             " (got '" + std::string(tuple) + "')");
    at = end;
  }
}

}  // namespace

void check_kml_numbers(const MissionReader& reader, const std::string& text) {
  const Xml root = parse_xml(reader, text);
  std::size_t lines = 0, others = 0, speeds = 0;
  each_element(root.get(), false, [&](const CPLXMLNode& element, bool in_line_string) {
    if (local_name(element) == "Data") {  // a path's speed, <Data name="speed_mps"><value>
      const CPLXMLNode* name = child_named(element, "name", CXT_Attribute);
      const CPLXMLNode* value = child_named(element, "value", CXT_Element);
      if (name == nullptr || text_of(*name) != kSpeedKey) return;
      const std::string item = "Data speed_mps " + std::to_string(speeds++);
      if (value == nullptr) reader.fail(item, "no <value> (the path's speed, m/s)");
      reader.number(text_of(*value), item, kSpeedKey);
      return;
    }
    if (local_name(element) != "coordinates") return;
    const std::string item = in_line_string ? "LineString " + std::to_string(lines++)
                                            : "coordinates " + std::to_string(others++);
    check_kml_tuples(reader, text_of(element), item, in_line_string);
  });
}

void check_gpx_numbers(const MissionReader& reader, const std::string& text) {
  const Xml root = parse_xml(reader, text);
  std::size_t counts[2] = {0, 0};
  std::size_t speeds = 0;
  each_element(root.get(), false, [&](const CPLXMLNode& element, bool) {
    const std::string_view name = local_name(element);
    if (name == kSpeedKey)  // a route's speed, in its extensions
      reader.number(text_of(element), "extension speed_mps " + std::to_string(speeds++), kSpeedKey);
    if (name != "rtept" && name != "trkpt") return;
    const std::string item = std::string(name) + " " + std::to_string(counts[name == "trkpt"]++);
    for (const char* key : {"lat", "lon"}) {
      const CPLXMLNode* attribute = child_named(element, key, CXT_Attribute);
      if (attribute == nullptr) reader.fail(item, std::string("no ") + key + " attribute");
      reader.number(text_of(*attribute), item, key);
    }
    const CPLXMLNode* ele = child_named(element, "ele", CXT_Element);
    if (ele == nullptr) reader.fail(item, "no <ele> (the path's altitude above mean sea level)");
    reader.number(text_of(*ele), item, "ele");
  });
}

}  // namespace columba::mission
