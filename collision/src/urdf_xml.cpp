// The SRDF reader and the URDF index (urdf_xml.hpp), on tinyxml2.
#include "urdf_xml.hpp"

#include <tinyxml2.h>

#include <charconv>
#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate::detail {

namespace {

// One finite number, surrounded by nothing but blanks; locale-independent.
bool parseNumber(const char* text, double& out) {
  std::string_view s(text);
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

std::string xmlError(const tinyxml2::XMLDocument& doc) {
  const char* why = doc.ErrorStr();
  return why ? std::string(why) : std::string(doc.ErrorName());
}

class SrdfReader {
 public:
  explicit SrdfReader(const std::string& source) : source_(source) {}

  const char* required(const tinyxml2::XMLElement* e, const char* attribute) const {
    const char* v = e->Attribute(attribute);
    if (!v || !*v)
      throw InputError(at(source_, e->GetLineNum()) + "<" + e->Name() + ">: attribute '" +
                       attribute + "' is missing");
    return v;
  }

  SrdfGroupState groupState(const tinyxml2::XMLElement* e) const {
    SrdfGroupState s;
    s.name = required(e, "name");
    s.line = e->GetLineNum();
    if (const char* g = e->Attribute("group")) s.group = g;
    for (const auto* j = e->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      SrdfJointValue v;
      v.joint = required(j, "name");
      v.line = j->GetLineNum();
      const char* text = required(j, "value");
      if (!parseNumber(text, v.value))
        throw InputError(at(source_, v.line) + "group_state '" + s.name + "': joint '" + v.joint +
                         "': value '" + text + "' is not a finite number");
      s.values.push_back(v);
    }
    return s;
  }

 private:
  const std::string& source_;
};

}  // namespace

std::string at(const std::string& source, int line) {
  return line > 0 ? source + ":" + std::to_string(line) + ": " : source + ": ";
}

Srdf parseSrdf(const std::string& text, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(at(source, doc.ErrorLineNum()) +
                     "the SRDF does not parse (tinyxml2: " + xmlError(doc) + ")");
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    throw InputError(at(source, robot ? robot->GetLineNum() : 0) +
                     "the SRDF's root element must be <robot>");
  const SrdfReader reader(source);
  Srdf srdf;
  for (const auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "group_state") {
      srdf.group_states.push_back(reader.groupState(e));
    } else if (name == "end_effector") {
      srdf.end_effectors.push_back(
          {reader.required(e, "name"), reader.required(e, "parent_link"), e->GetLineNum()});
    } else if (name == "disable_collisions") {
      srdf.disabled.push_back(
          {reader.required(e, "link1"), reader.required(e, "link2"), e->GetLineNum()});
    }
  }
  return srdf;
}

int UrdfIndex::linkLine(const std::string& name) const {
  const auto it = link_line.find(name);
  return it == link_line.end() ? 0 : it->second;
}

int UrdfIndex::jointLine(const std::string& name) const {
  const auto it = joint_line.find(name);
  return it == joint_line.end() ? 0 : it->second;
}

int UrdfIndex::collisionLine(const std::string& link, int k) const {
  const auto it = collision_lines.find(link);
  if (it == collision_lines.end() || k < 0 || k >= static_cast<int>(it->second.size())) return 0;
  return it->second[k];
}

UrdfIndex indexUrdf(const std::string& text) {
  UrdfIndex index;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) return index;
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot) return index;
  for (const auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (!name) continue;
    index.link_line.emplace(name, e->GetLineNum());
    index.link_order.emplace(name, static_cast<int>(index.link_order.size()));
    auto& lines = index.collision_lines[name];
    for (const auto* c = e->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision"))
      lines.push_back(c->GetLineNum());
  }
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
    if (const char* name = e->Attribute("name")) index.joint_line.emplace(name, e->GetLineNum());
  index.ok = true;
  return index;
}

}  // namespace imitate::detail
