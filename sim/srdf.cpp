#include "sim/srdf.hpp"

#include "base/utf8.hpp"
#include "sim/error.hpp"
#include "sim/regular_file.hpp"
#include "sim/xml_depth.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

namespace saycan::sim {
namespace {

std::string at_line(const TiXmlElement& e) { return "line " + std::to_string(e.Row()) + ": "; }

std::string attribute(const TiXmlElement& e, const char* name) {
  const char* value = e.Attribute(name);
  if (value == nullptr) throw SimError(at_line(e) + "<" + e.ValueStr() + "> has no " + name + " attribute");
  return value;
}

std::string optional_attribute(const TiXmlElement& e, const char* name) {
  const char* value = e.Attribute(name);
  return value == nullptr ? std::string() : std::string(value);
}

// A joint's value: one number, or several apart by spaces for a joint of more than one
// degree of freedom, each finite.
std::vector<double> numbers_of(const TiXmlElement& e, const std::string& text) {
  std::vector<double> values;
  const char* p = text.data();
  const char* end = p + text.size();
  while (true) {
    while (p < end && std::string_view(" \t\r\n").find(*p) != std::string_view::npos) ++p;
    if (p == end) break;
    double v = 0.0;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || !std::isfinite(v) ||
        (next < end && std::string_view(" \t\r\n").find(*next) == std::string_view::npos)) {
      throw SimError(at_line(e) + "value '" + text + "' is not a list of finite numbers");
    }
    values.push_back(v);
    p = next;
  }
  if (values.empty()) throw SimError(at_line(e) + "<joint> has an empty value");
  return values;
}

// TinyXML's own escaping, which its parser undoes: &, <, >, quotes and control characters.
std::string escaped(const std::string& text) {
  std::string out;
  TiXmlBase::EncodeString(text, &out);
  return out;
}

// The shortest text that reads back as the same double.
std::string number_text(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, end);
}

bool is_digest(std::string_view text) {
  return text.size() == 16 &&
         std::all_of(text.begin(), text.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// Refuses, before TinyXML sees it, what it would take too long or too deep to refuse itself.
void check_shape(std::string_view text) {
  if (text.find('\0') != std::string_view::npos) throw SimError("not an SRDF: it holds a NUL byte");
  if (const auto at = base::invalid_utf8_at(text); at != std::string_view::npos)
    throw SimError("not an SRDF: byte " + std::to_string(at) + " is not valid UTF-8");
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) throw SimError("not an SRDF: the document is empty");
  if (text[first] != '<') throw SimError("not an SRDF: the document is not XML (it does not begin with '<')");
  // Every element begins with '<', so their count is at most the count of '<'.
  if (static_cast<std::size_t>(std::count(text.begin(), text.end(), '<')) > kMaxSrdfElements)
    throw SimError("not an SRDF: more than " + std::to_string(kMaxSrdfElements) + " elements (the limit for an SRDF)");
  if (xml_nesting_depth(text, kMaxSrdfDepth) > kMaxSrdfDepth)
    throw SimError("not an SRDF: elements nested more than " + std::to_string(kMaxSrdfDepth) +
                   " deep (the limit for an SRDF)");
}

}  // namespace

Srdf Srdf::parse(const std::string& xml) {
  std::string_view text(xml);
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  check_shape(text);
  TiXmlDocument doc;
  doc.Parse(std::string(text).c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    throw SimError("not an SRDF: line " + std::to_string(doc.ErrorRow()) + ": " + doc.ErrorDesc());
  }
  const TiXmlElement* root = doc.RootElement();
  if (root == nullptr || root->ValueStr() != "robot") {
    throw SimError("not an SRDF: the root element is " + (root ? "<" + root->ValueStr() + ">" : "missing") +
                   ", not <robot>");
  }
  Srdf srdf;
  srdf.robot_name = attribute(*root, "name");
  for (const TiXmlElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string& tag = e->ValueStr();
    if (tag == "disable_collisions") {
      srdf.disabled.push_back({attribute(*e, "link1"), attribute(*e, "link2"), optional_attribute(*e, "reason")});
    } else if (tag == "group") {
      const std::string group = attribute(*e, "name");
      for (const TiXmlElement* c = e->FirstChildElement("chain"); c != nullptr; c = c->NextSiblingElement("chain"))
        srdf.chains.push_back({group, attribute(*c, "base_link"), attribute(*c, "tip_link")});
    } else if (tag == "group_state") {
      GroupState state{attribute(*e, "name"), attribute(*e, "group"), {}};
      for (const TiXmlElement* j = e->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint"))
        state.joints.push_back({attribute(*j, "name"), numbers_of(*j, attribute(*j, "value"))});
      srdf.states.push_back(std::move(state));
    } else if (tag == "saycan") {
      if (!srdf.digest.empty()) throw SimError(at_line(*e) + "a second <saycan> element");
      srdf.digest = attribute(*e, "digest");
      if (!is_digest(srdf.digest))
        throw SimError(at_line(*e) + "digest '" + srdf.digest + "' is not 16 lowercase hex digits");
    }
  }
  return srdf;
}

Srdf Srdf::load(const std::filesystem::path& file) {
  const std::string xml = read_regular_file(file, kMaxSrdfBytes, "an SRDF file");
  try {
    return parse(xml);
  } catch (const SimError& e) {
    throw SimError(file.string() + ": " + e.what());
  }
}

std::string Srdf::to_xml() const {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<robot name=\"" + escaped(robot_name) + "\">\n";
  if (!digest.empty()) out += "  <saycan digest=\"" + escaped(digest) + "\"/>\n";
  for (const auto& c : chains) {
    out += "  <group name=\"" + escaped(c.group) + "\">\n";
    out += "    <chain base_link=\"" + escaped(c.base_link) + "\" tip_link=\"" + escaped(c.tip_link) + "\"/>\n";
    out += "  </group>\n";
  }
  for (const auto& s : states) {
    out += "  <group_state name=\"" + escaped(s.name) + "\" group=\"" + escaped(s.group) + "\">\n";
    for (const auto& j : s.joints) {
      std::string values;
      for (double v : j.values) {
        if (!values.empty()) values += ' ';
        values += number_text(v);
      }
      out += "    <joint name=\"" + escaped(j.joint) + "\" value=\"" + values + "\"/>\n";
    }
    out += "  </group_state>\n";
  }
  for (const auto& d : disabled) {
    out += "  <disable_collisions link1=\"" + escaped(d.link1) + "\" link2=\"" + escaped(d.link2) + "\" reason=\"" +
           escaped(d.reason) + "\"/>\n";
  }
  out += "</robot>\n";
  return out;
}

}  // namespace saycan::sim
