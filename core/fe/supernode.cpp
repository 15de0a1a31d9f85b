#include "fe/supernode.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>

#include "base/input_error.h"

namespace ftb::fe {

namespace {

const char* kSyntax =
    "use [NAME@]node=ID | at=X,Y,Z | bore=CX,CY,CZ:AX,AY,AZ:R[:tol=T][:span=A0,A1][:rbe2|:rbe3] "
    "| sphere=CX,CY,CZ:R[:rbe2|:rbe3]";

// A SPEC comes from the command line (or a caller's text), not from a file.
[[noreturn]] void fail(const std::string& subject, const std::string& spec,
                       const std::string& message) {
  throw InputError(SourceLocation{"command line", 0, 0}, subject + " '" + spec + "'", message,
                   kSyntax);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = s.find(sep, start);
    out.push_back(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
    if (pos == std::string::npos) return out;
    start = pos + 1;
  }
}

double number(const std::string& text, const std::string& what, const std::string& subject,
              const std::string& spec) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(v))
    fail(subject, spec, what + ": '" + text + "' is not a number");
  return v;
}

Eigen::Vector3d vector3(const std::string& text, const std::string& what,
                        const std::string& subject, const std::string& spec) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != 3)
    fail(subject, spec, what + ": expected three comma-separated numbers, got '" + text + "'");
  return {number(parts[0], what, subject, spec), number(parts[1], what, subject, spec),
          number(parts[2], what, subject, spec)};
}

// Shortest text that reads back to the same double.
std::string num(double v) {
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + "," + num(v.y()) + "," + num(v.z());
}

}  // namespace

std::string SupernodeSpec::str() const {
  std::string s = name.empty() ? "" : name + "@";
  const std::string sp = spider == Spider::kRbe2 ? ":rbe2" : ":rbe3";
  switch (kind) {
    case Kind::kNode:
      return s + "node=" + std::to_string(node);
    case Kind::kNearestNode:
      return s + "at=" + vec(point);
    case Kind::kBore:
      s += "bore=" + vec(point) + ":" + vec(axis) + ":" + num(radius);
      if (tolerance > 0.0) s += ":tol=" + num(tolerance);
      if (limit_axial) s += ":span=" + num(axial_min) + "," + num(axial_max);
      return s + sp;
    case Kind::kSphere:
      return s + "sphere=" + vec(point) + ":" + num(radius) + sp;
  }
  return s;
}

SupernodeSpec SupernodeSpec::parse(const std::string& spec, const std::string& subject) {
  SupernodeSpec out;
  std::string body = spec;
  const std::size_t at_sign = body.find('@');
  if (at_sign != std::string::npos) {
    out.name = body.substr(0, at_sign);
    body = body.substr(at_sign + 1);
    if (out.name.empty()) fail(subject, spec, "empty name before '@'");
  }
  const std::size_t eq = body.find('=');
  if (eq == std::string::npos)
    fail(subject, spec, "expected KIND=..., KIND one of node, at, bore, sphere");
  const std::string kind = body.substr(0, eq);
  const std::vector<std::string> fields = split(body.substr(eq + 1), ':');
  auto options = [&](std::size_t first) {
    for (std::size_t k = first; k < fields.size(); ++k) {
      const std::string& f = fields[k];
      if (f == "rbe2") {
        out.spider = Spider::kRbe2;
      } else if (f == "rbe3") {
        out.spider = Spider::kRbe3;
      } else if (f.rfind("tol=", 0) == 0 && out.kind == Kind::kBore) {
        out.tolerance = number(f.substr(4), "tol", subject, spec);
        if (!(out.tolerance > 0.0)) fail(subject, spec, "tol must be positive");
      } else if (f.rfind("span=", 0) == 0 && out.kind == Kind::kBore) {
        const std::vector<std::string> ab = split(f.substr(5), ',');
        if (ab.size() != 2) fail(subject, spec, "span: expected A0,A1");
        out.limit_axial = true;
        out.axial_min = number(ab[0], "span", subject, spec);
        out.axial_max = number(ab[1], "span", subject, spec);
        if (!(out.axial_min < out.axial_max))
          fail(subject, spec, "span=A0,A1 needs A0 < A1 (axial coordinates along the axis)");
      } else {
        fail(subject, spec, "unknown field '" + f + "'");
      }
    }
  };
  if (kind == "node") {
    out.kind = Kind::kNode;
    if (fields.size() != 1) fail(subject, spec, "node= takes one node id");
    // Digits only, as a GRID id is written: "1e3" or "12.0" are typos more often than ids.
    const std::string& text = fields[0];
    if (text.empty() || text.size() > 15 ||
        text.find_first_not_of("0123456789") != std::string::npos || std::stoll(text) < 1)
      fail(subject, spec, "node id must be a positive integer, got '" + text + "'");
    out.node = static_cast<Id>(std::stoll(text));
  } else if (kind == "at") {
    out.kind = Kind::kNearestNode;
    if (fields.size() != 1) fail(subject, spec, "at= takes one point X,Y,Z");
    out.point = vector3(fields[0], "point", subject, spec);
  } else if (kind == "bore") {
    out.kind = Kind::kBore;
    if (fields.size() < 3) fail(subject, spec, "bore= needs centre:axis:radius");
    out.point = vector3(fields[0], "centre", subject, spec);
    out.axis = vector3(fields[1], "axis", subject, spec);
    if (out.axis.norm() == 0.0) fail(subject, spec, "the axis must not be zero");
    out.radius = number(fields[2], "radius", subject, spec);
    if (!(out.radius > 0.0)) fail(subject, spec, "the radius must be positive");
    options(3);
  } else if (kind == "sphere") {
    out.kind = Kind::kSphere;
    if (fields.size() < 2) fail(subject, spec, "sphere= needs centre:radius");
    out.point = vector3(fields[0], "centre", subject, spec);
    out.radius = number(fields[1], "radius", subject, spec);
    if (!(out.radius > 0.0)) fail(subject, spec, "the radius must be positive");
    options(2);
  } else {
    fail(subject, spec, "unknown kind '" + kind + "'");
  }
  return out;
}

SupernodeSpec SupernodeSpec::scaled(double factor) const {
  SupernodeSpec s = *this;
  s.point *= factor;
  s.radius *= factor;
  s.tolerance *= factor;
  s.axial_min *= factor;
  s.axial_max *= factor;
  return s;
}

std::vector<PlacedSupernode> placeSupernodes(FeModel& model,
                                             const std::vector<SupernodeSpec>& specs) {
  // Candidates for coordinate-based placement: nodes that carry elements.
  std::set<Id> candidate_ids;
  for (const auto& [id, e] : model.elements)
    candidate_ids.insert(e.nodes.begin(), e.nodes.end());
  std::vector<std::pair<Id, Eigen::Vector3d>> candidates;
  for (Id id : candidate_ids) {
    const auto it = model.nodes.find(id);
    if (it != model.nodes.end()) candidates.emplace_back(id, it->second.x_basic);
  }
  Id next_node = model.nodes.empty() ? 1 : model.nodes.rbegin()->first + 1;
  Id next_element = model.elements.empty() ? 1 : model.elements.rbegin()->first + 1;
  for (const auto& r : model.rbe2s)
    next_element = std::max(next_element, r.id + 1);
  for (const auto& r : model.rbe3s)
    next_element = std::max(next_element, r.id + 1);
  for (const auto& m : model.masses)
    next_element = std::max(next_element, m.id + 1);

  std::vector<PlacedSupernode> placed;
  std::set<Id> used;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    PlacedSupernode p;
    p.spec = specs[k];
    p.name = specs[k].name.empty() ? "S" + std::to_string(k + 1) : specs[k].name;
    const SupernodeSpec& s = p.spec;
    // The SPEC is placed in this mesh: its file is where the miss is, the SPEC says which one.
    const std::string subject = "supernode " + p.name + " (" + s.str() + ")";
    const SourceLocation loc{model.source_file, 0, 0};
    switch (s.kind) {
      case SupernodeSpec::Kind::kNode: {
        const auto it = model.nodes.find(s.node);
        if (it == model.nodes.end())
          throw InputError(loc, subject, "no GRID " + std::to_string(s.node) + " in the mesh",
                           "give the id of an existing GRID, or place it with at=X,Y,Z");
        p.node = s.node;
        p.position = it->second.x_basic;
        break;
      }
      case SupernodeSpec::Kind::kNearestNode: {
        if (candidates.empty())
          throw InputError(loc, subject, "the mesh has no element nodes to choose from");
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [id, x] : candidates) {
          const double d = (x - s.point).norm();
          if (d < best) best = d, p.node = id, p.position = x;
        }
        p.distance = best;
        break;
      }
      case SupernodeSpec::Kind::kBore:
      case SupernodeSpec::Kind::kSphere: {
        const bool bore = s.kind == SupernodeSpec::Kind::kBore;
        const Eigen::Vector3d a = s.axis.normalized();
        const double tol = s.tolerance > 0.0 ? s.tolerance : 0.01 * s.radius;
        double nearest_miss = std::numeric_limits<double>::infinity();
        for (const auto& [id, x] : candidates) {
          const Eigen::Vector3d d = x - s.point;
          double miss;
          if (bore) {
            const double axial = d.dot(a);
            const double radial = (d - axial * a).norm();
            if (s.limit_axial && (axial < s.axial_min - tol || axial > s.axial_max + tol)) continue;
            miss = std::abs(radial - s.radius) - tol;
          } else {
            miss = d.norm() - s.radius;
          }
          if (miss <= 0.0)
            p.spider_nodes.push_back(id);
          else
            nearest_miss = std::min(nearest_miss, miss);
        }
        if (p.spider_nodes.empty()) {
          char hint[160];
          std::snprintf(hint, sizeof hint,
                        "the nearest node misses it by %.6g (in the mesh's length unit); check "
                        "the centre, axis and radius, or widen tol=",
                        nearest_miss);
          throw InputError(loc, subject,
                           std::string("the ") + (bore ? "bore" : "sphere") + " catches no node",
                           hint);
        }
        if (p.spider_nodes.size() < 3)
          throw InputError(loc, subject,
                           "the spider catches only " + std::to_string(p.spider_nodes.size()) +
                               " node(s); at least 3 non-collinear nodes are needed",
                           "widen tol= or the radius");
        p.node = next_node++;
        p.position = s.point;
        Node grid;
        grid.id = p.node;
        grid.x_basic = s.point;
        grid.where = loc;
        model.nodes.emplace(p.node, grid);
        p.spider_element = next_element++;
        if (s.spider == SupernodeSpec::Spider::kRbe2) {
          Rbe2 r;
          r.id = p.spider_element;
          r.independent_node = p.node;
          r.components = 123;  // the translations of the (solid) nodes follow the centre rigidly
          r.dependent_nodes = p.spider_nodes;
          r.where = loc;
          model.rbe2s.push_back(r);
          p.spider = "RBE2";
        } else {
          Rbe3 r;
          r.id = p.spider_element;
          r.ref_node = p.node;
          r.ref_components = 123456;
          Rbe3::Group g;
          g.weight = 1.0;
          g.components = 123;
          g.nodes = p.spider_nodes;
          r.groups.push_back(g);
          r.where = loc;
          model.rbe3s.push_back(r);
          p.spider = "RBE3";
        }
        break;
      }
    }
    if (!used.insert(p.node).second)
      throw InputError(loc, subject,
                       "node " + std::to_string(p.node) + " is already another supernode",
                       "each supernode needs its own node");
    placed.push_back(std::move(p));
  }
  return placed;
}

}  // namespace ftb::fe
