// `sentinel.Scenario` (docs/python.md "Scenarios"): read from a file, a dict in the file's
// schema, or keyword arguments; every one validated by the library's own reader, so that a
// scenario means in Python exactly what it means to the CLI.
#include <algorithm>
#include <array>
#include <iomanip>
#include <sstream>

#include "bindings.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"

namespace sentinel::python {
namespace {

/// The keyword arguments of Scenario(...) and replace(...), and the schema field each sets
/// (docs/model.md §1 and the scenario files' schema).
const std::array<std::pair<const char*, const char*>, 14> kFields = {{
    {"width", "arena.width"},
    {"height", "arena.height"},
    {"safe_center", "safe_house.center"},
    {"safe_radius", "safe_house.radius"},
    {"pursuer", "pursuer.position"},
    {"pursuer_speed", "pursuer.speed"},
    {"capture_radius", "pursuer.capture_radius"},
    {"heading", "pursuer.heading"},
    {"turn_radius", "pursuer.turn_radius"},
    {"evaders", "evaders.positions"},
    {"evader_speed", "evaders.speed"},
    {"evader_speeds", "evaders.speeds"},
    {"time_step", "simulation.time_step"},
    {"time_limit", "simulation.time_limit"},
}};

/// The library names schema fields; keyword arguments name their own. Longest first, so that
/// "pursuer.position" is not read as "pursuer" + ".position".
InputError in_keyword_terms(const InputError& error) {
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto& [name, field] : kFields) names.emplace_back(field, name);
  std::string field = error.field();
  for (const auto& [library, keyword] : names)
    if (field.rfind(library, 0) == 0) {
      field = keyword + field.substr(library.size());
      break;
    }
  std::vector<std::pair<std::string, std::string>> exact = names;
  exact.emplace_back(error.field(), field);
  return in_argument_terms(error, exact);
}

PyScenario from_text(const std::string& text, const std::string& source) {
  return {parse_scenario(text, source), read_closed_loop_section(text, source)};
}

/// The scenario in the file schema, with its closed_loop section when it has one (its seed is
/// a run's, not the file's).
nlohmann::json schema_of(const PyScenario& s) {
  nlohmann::json j = scenario_to_json(s.scenario);
  if (s.closed_loop) {
    j["closed_loop"] = closed_loop_settings_to_json(*s.closed_loop);
    j["closed_loop"].erase("seed");
  }
  return j;
}

PyScenario from_dict(const py::handle& dict, const std::string& source) {
  // NaN written as .nan, so that the reader names the field that holds it, as in a file.
  return from_text(yaml_text(dict, source), source);
}

PyScenario from_path(const py::handle& path) {
  const std::string name = path_text(path);
  return from_text(read_text_file(name, "scenario file", kMaxScenarioBytes), name);
}

/// The keywords of Scenario(...) and of replace(...) (which also takes k).
Parameters keyword_parameters(const char* function, bool with_k) {
  std::vector<Parameters::Parameter> parameters;
  for (const auto& [name, field] : kFields) parameters.push_back({name, "None"});
  if (with_k) parameters.push_back({"k", "None"});
  return Parameters(function, 0, std::move(parameters));
}

/// `base` (in the schema) with the keyword arguments set; the result read as any file is.
PyScenario with_fields(const nlohmann::json& base, const py::kwargs& fields, bool with_k) {
  // Unknown keywords first, named with the allowed ones.
  (void)keyword_parameters(with_k ? "replace" : "Scenario", with_k).bind(py::args(), fields);
  // The values are set in the document as Python objects and the whole written as text with
  // NaN as .nan, as a dict is read (from_dict): then a NaN reaches the reader's finiteness rule
  // and gets the CLI's message for a .nan in that field of a file.
  const py::dict document = to_python(base);
  std::optional<double> k;
  std::string k_given;
  for (const auto& [key, value] : fields) {
    const std::string name = py::str(key);
    if (name == "k") {
      k = real_argument("k", value, 1.0, true);
      k_given = py::repr(value);
      continue;
    }
    (void)yaml_text(value, name);  // a value JSON cannot hold, named by its keyword
    const std::string path = std::find_if(kFields.begin(), kFields.end(), [&](const auto& f) {
                               return name == f.first;
                             })->second;
    const std::string section = path.substr(0, path.find('.'));
    if (!document.contains(section)) document[py::str(section)] = py::dict();
    py::dict target = document[py::str(section)];
    const std::string member = path.substr(path.find('.') + 1);
    // replace(turn_radius=None, heading=None): back to the pursuer that turns on the spot.
    if (value.is_none() && (name == "heading" || name == "turn_radius")) {
      if (target.contains(member.c_str())) PyDict_DelItemString(target.ptr(), member.c_str());
      continue;
    }
    target[py::str(member)] = value;
    // A common speed and a speed per evader replace each other (the schema takes one).
    if (name == "evader_speed" && target.contains("speeds"))
      PyDict_DelItemString(target.ptr(), "speeds");
    if (name == "evader_speeds" && target.contains("speed"))
      PyDict_DelItemString(target.ptr(), "speed");
  }
  if (k) {
    if (fields.contains("pursuer_speed"))
      throw InputError("k", k_given, "sets pursuer_speed (k·evader_speed): give one");
    const py::object evaders =
        document.contains("evaders") ? py::object(document["evaders"]) : py::dict();
    const py::object evader_speed =
        evaders.contains("speed") ? py::object(evaders["speed"]) : py::object(py::none());
    if (evader_speed.is_none() || PyBool_Check(evader_speed.ptr()) ||
        !(PyFloat_Check(evader_speed.ptr()) || PyLong_Check(evader_speed.ptr()) ||
          py::hasattr(evader_speed, "__float__")))
      throw InputError("k", k_given,
                       "sets pursuer_speed to k·evader_speed: give evader_speed (a number) too");
    // A speed the reader would refuse is named as such, not as the pursuer's.
    const double speed = real_argument("evader_speed", evader_speed, 0.0, false);
    py::dict pursuer = document.contains("pursuer") ? py::dict(document["pursuer"]) : py::dict();
    pursuer["speed"] = py::float_(*k * speed);
    document["pursuer"] = pursuer;
  }
  try {
    return from_text(yaml_text(document, "Scenario"), "Scenario");
  } catch (const InputError& e) {
    throw in_keyword_terms(e);
  }
}

py::array_t<double> points_array(const std::vector<Vec2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    view(static_cast<py::ssize_t>(i), 0) = points[i].x();
    view(static_cast<py::ssize_t>(i), 1) = points[i].y();
  }
  return out;
}

py::tuple point_tuple(const Vec2& x) {
  return py::make_tuple(x.x(), x.y());
}

}  // namespace

PyScenario scenario_argument(const py::handle& value, const Scenario& fallback) {
  if (value.is_none()) return {fallback, std::nullopt};
  if (py::isinstance<PyScenario>(value)) return value.cast<PyScenario>();
  if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__")) return from_path(value);
  if (py::isinstance<py::dict>(value)) return from_dict(value, "scenario");
  throw InputError("scenario", std::string(py::repr(value)).substr(0, 80),
                   "must be a Scenario, a path to a scenario file (YAML or JSON), or a dict in "
                   "the scenario schema");
}

void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario", R"doc(
A game: arena, safe house, pursuer, evaders and the simulator's step (docs/model.md §1).

    Scenario()                   the built-in scenario (as `sentinel plan` with no file)
    Scenario("game.yaml")        a scenario file, YAML or JSON (as the CLI reads it)
    Scenario({"arena": ...})     a dict in the file's schema
    Scenario(width=5, height=5, pursuer=(3.5, 2.5), pursuer_speed=1.5,
             evaders=[(0.5, 1), (0.5, 4)], evader_speed=1.0, capture_radius=0.0)

Keyword fields: width, height, safe_center, safe_radius, pursuer, pursuer_speed,
capture_radius, heading, turn_radius, evaders, evader_speed, time_step, time_limit; those left
out take the file schema's defaults (no turn_radius: a pursuer that turns on the spot; a
vehicle needs its heading too, docs/model.md §7). Bad values raise InputError naming the
field.)doc")
      .def(py::init([](const py::args& args, const py::kwargs& keywords) {
        // Scenario(source) or Scenario(**fields), bound by hand so that an unknown keyword
        // is named with the fields' list. `source=` is taken by name too.
        py::kwargs fields;
        py::object source = py::none();
        for (const auto& [key, value] : keywords) {
          if (std::string(py::str(key)) == "source" && args.empty())
            source = py::reinterpret_borrow<py::object>(value);
          else
            fields[key] = value;
        }
        if (args.size() > 1)
          throw py::type_error("Scenario() takes at most 1 positional argument (source) but " +
                               std::to_string(args.size()) + " were given");
        if (!args.empty()) source = args[0];
        if (!source.is_none() && !fields.empty())
          throw py::type_error("Scenario takes a file or a dict, or keyword fields, not both");
        if (!fields.empty()) return with_fields(nlohmann::json::object(), fields, false);
        return scenario_argument(source, default_scenario());
      }))
      .def_static(
          "builtin",
          [] {
            return PyScenario{default_scenario(), std::nullopt};
          },
          "The built-in scenario: a thesis-like SP2E case (5 m arena, k = 1.5, r = 0).")
      .def_static(
          "robot",
          [] {
            return PyScenario{default_robot_scenario(), std::nullopt};
          },
          "`sentinel run`'s built-in robot case (thesis §6.3, Fig. 6.4).")
      .def_static("load", &from_path, py::arg("path"), "Reads a scenario file (YAML or JSON).")
      .def_static(
          "from_dict", [](const py::dict& d) { return from_dict(d, "scenario"); }, py::arg("d"),
          "A scenario from a dict in the file's schema (its closed_loop section included).")
      .def_static("from_text", &from_text, py::arg("text"), py::arg("source") = "scenario",
                  "A scenario from YAML or JSON text; `source` names it in errors.")
      .def(
          "replace",
          [](const PyScenario& self, const py::args& args, const py::kwargs& fields) {
            if (!args.empty())
              throw py::type_error("Scenario.replace() takes keyword fields only (" +
                                   keyword_parameters("replace", true).names() + ")");
            PyScenario out = with_fields(scenario_to_json(self.scenario), fields, true);
            out.closed_loop = self.closed_loop;
            return out;
          },
          "A copy with the keyword fields changed; k=... sets pursuer_speed to k·evader_speed.")
      .def("to_dict", [](const PyScenario& self) { return to_python(schema_of(self)); })
      .def("to_json", [](const PyScenario& self) { return schema_of(self).dump(); })
      .def_property_readonly("width", [](const PyScenario& s) { return s.scenario.arena.width; })
      .def_property_readonly("height", [](const PyScenario& s) { return s.scenario.arena.height; })
      .def_property_readonly(
          "safe_center",
          [](const PyScenario& s) { return point_tuple(s.scenario.safe_house.center); })
      .def_property_readonly("safe_radius",
                             [](const PyScenario& s) { return s.scenario.safe_house.radius; })
      .def_property_readonly(
          "pursuer", [](const PyScenario& s) { return point_tuple(s.scenario.pursuer.position); })
      .def_property_readonly("pursuer_speed",
                             [](const PyScenario& s) { return s.scenario.pursuer.speed; })
      .def_property_readonly("capture_radius",
                             [](const PyScenario& s) { return s.scenario.pursuer.capture_radius; })
      .def_property_readonly(
          "heading", [](const PyScenario& s) { return s.scenario.pursuer.heading; },
          "The pursuer's heading at the start (rad, counter-clockwise from +x), or None.")
      .def_property_readonly(
          "turn_radius", [](const PyScenario& s) { return s.scenario.pursuer.turn_radius; },
          "A vehicle's minimum turn radius (m), or None for a pursuer that turns on the spot.")
      .def_property_readonly(
          "evaders", [](const PyScenario& s) { return points_array(s.scenario.evaders.positions); },
          "The evaders' starts, an (n, 2) float64 array.")
      .def_property_readonly(
          "evader_speed", [](const PyScenario& s) { return s.scenario.evaders.speed; },
          "The evaders' common speed (with a speed per evader: the fastest).")
      .def_property_readonly(
          "evader_speeds",
          [](const PyScenario& s) {
            std::vector<double> speeds;
            for (std::size_t i = 0; i < s.scenario.evader_count(); ++i)
              speeds.push_back(s.scenario.evaders.speed_of(i));
            return speeds;
          },
          "Every evader's speed, in order.")
      .def_property_readonly("k", [](const PyScenario& s) { return s.scenario.speed_ratio(); })
      .def_property_readonly("evader_count",
                             [](const PyScenario& s) { return s.scenario.evader_count(); })
      .def_property_readonly("time_step",
                             [](const PyScenario& s) { return s.scenario.simulation.time_step; })
      .def_property_readonly("time_limit",
                             [](const PyScenario& s) { return s.scenario.simulation.time_limit; })
      .def_property_readonly(
          "closed_loop",
          [](const PyScenario& s) -> py::object {
            if (!s.closed_loop) return py::none();
            nlohmann::json j = closed_loop_settings_to_json(*s.closed_loop);
            j.erase("seed");
            return to_python(j);
          },
          "The closed_loop section (dict) that run() flies with, or None.")
      .def_property_readonly(
          "warnings", [](const PyScenario& s) { return validate(s.scenario); },
          "What `sentinel check` warns of (e.g. an evader off the entry boundary).")
      .def(py::pickle([](const PyScenario& s) { return schema_of(s).dump(); },
                      [](const std::string& text) { return from_text(text, "pickled scenario"); }))
      .def("__eq__",
           [](const PyScenario& a, const py::object& b) {
             return py::isinstance<PyScenario>(b) &&
                    schema_of(a) == schema_of(b.cast<PyScenario>());
           })
      .def("__repr__", [](const PyScenario& s) {
        const Scenario& sc = s.scenario;
        std::ostringstream k;
        k << std::setprecision(6) << sc.speed_ratio();  // 0.15 / 0.1 is 1.4999999999999998
        return "<sentinel.Scenario " + format_number(sc.arena.width) + " x " +
               format_number(sc.arena.height) + " m, k = " + k.str() +
               ", r = " + format_number(sc.pursuer.capture_radius) +
               (sc.pursuer.turn_radius ? ", ρ = " + format_number(*sc.pursuer.turn_radius) : "") +
               ", " + std::to_string(sc.evader_count()) + " evader" +
               (sc.evader_count() == 1 ? "" : "s") + ">";
      });
}

}  // namespace sentinel::python
