// `sentinel.Result` (docs/python.md "Results"): what every method returns, the same document
// the CLI's `--json` writes, with its trajectory as NumPy views of the samples.
#include <cmath>
#include <fstream>
#include <limits>

#include "bindings.hpp"
#include "sentinel/export.hpp"
#include "sentinel/io.hpp"
#include "sentinel/plot.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"

namespace sentinel::python {
namespace {

nlohmann::json points_json(const double* xy, std::size_t count) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t k = 0; k < count; ++k) out.push_back({xy[2 * k], xy[2 * k + 1]});
  return out;
}

}  // namespace

PyResult::PyResult(nlohmann::json document) : fields_(std::move(document)) {
  const JsonField root = JsonField::root(fields_, "", "this result");
  kind_ = root.at("kind").string();
  if (kind_ == "map") {
    map_ = read_map(fields_, "", "this result");
    return;
  }
  read_ = read_result(root, {});
  if (!read_->has_flight) return;
  // The samples, flat (the typed trajectory is dropped: the arrays are its only copy).
  Trajectory& tr = read_->result.flight.trajectory;
  t_ = std::move(tr.t);
  pursuer_.reserve(2 * t_.size());
  for (const Vec2& x : tr.pursuer) pursuer_.insert(pursuer_.end(), {x.x(), x.y()});
  heading_ = std::move(tr.heading);
  evader_count_ = tr.evaders.size();
  evaders_.reserve(2 * t_.size() * evader_count_);
  for (const auto& path : tr.evaders)
    for (const Vec2& x : path) evaders_.insert(evaders_.end(), {x.x(), x.y()});
  tr = Trajectory{};
  has_trajectory_ = true;
  fields_.erase("trajectory");
}

nlohmann::json PyResult::document() const {
  nlohmann::json j = fields_;
  if (!has_trajectory_) return j;
  nlohmann::json evaders = nlohmann::json::array();
  for (std::size_t i = 0; i < evader_count_; ++i)
    evaders.push_back(points_json(evaders_.data() + 2 * t_.size() * i, t_.size()));
  j["trajectory"] = {
      {"t", t_}, {"pursuer", points_json(pursuer_.data(), t_.size())}, {"evaders", evaders}};
  if (!heading_.empty()) j["trajectory"]["heading"] = heading_;  // (the member order is sorted)
  return j;
}

namespace {

/// A read-only NumPy view of `data` with `shape`, kept alive by `owner` (the PyResult).
py::array view(const std::vector<double>& data, std::vector<py::ssize_t> shape,
               const py::object& owner) {
  std::vector<py::ssize_t> strides(shape.size(), static_cast<py::ssize_t>(sizeof(double)));
  for (std::size_t d = shape.size(); d-- > 1;) strides[d - 1] = strides[d] * shape[d];
  py::array out(py::dtype::of<double>(), shape, strides, data.data(), owner);
  out.attr("flags").attr("writeable") = false;
  return out;
}

std::shared_ptr<PyResult> result_from_text(const std::string& text, const std::string& name) {
  nlohmann::json j = parse_json_text(text, name);
  if (!j.is_object()) throw InputError(name, j.type_name(), "must be a JSON object");
  check_json_format(j, name);
  return std::make_shared<PyResult>(std::move(j));
}

std::shared_ptr<PyResult> result_from_json(const py::object& source) {
  const std::string name = "result";
  if (py::isinstance<py::str>(source) || py::isinstance<py::bytes>(source))
    return result_from_text(source.cast<std::string>(), name);
  if (py::isinstance<py::dict>(source)) return result_from_text(to_json(source, name).dump(), name);
  throw InputError(name, std::string(py::repr(source)).substr(0, 60),
                   "must be a Sentinel result's JSON text or its dict");
}

/// A point as the tuple (x, y).
py::tuple tuple_of(const Vec2& p) {
  return py::make_tuple(p.x(), p.y());
}

py::object field_or_none(const PyResult& r, const char* key) {
  const auto it = r.fields().find(key);
  return it == r.fields().end() ? py::none() : to_python(*it);
}

bool given(const py::object& value) {
  return !value.is_none();
}

const Parameters& figure_parameters() {
  static const Parameters parameters("Result.figure", 1,
                                     {{"path", nullptr},
                                      {"kind", "None"},
                                      {"width", "0"},
                                      {"height", "0"},
                                      {"compare", "None"},
                                      {"label", "''"},
                                      {"compare_label", "''"}});
  return parameters;
}

const Parameters& export_parameters() {
  static const Parameters parameters("Result.export", 2,
                                     {{"path", nullptr},
                                      {"format", nullptr},
                                      {"origin", "None"},
                                      {"evaders", "False"},
                                      {"altitude", "None"},
                                      {"tolerance", "None"}});
  return parameters;
}

/// origin=(latitude, longitude) or (latitude, longitude, altitude).
GeoOrigin origin_argument(const py::object& value) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) ||
      (py::len(value) != 2 && py::len(value) != 3))
    throw InputError("origin", std::string(py::repr(value)).substr(0, 60),
                     "must be (latitude, longitude) or (latitude, longitude, altitude): degrees "
                     "and metres above the WGS 84 ellipsoid");
  const py::sequence items = value.cast<py::sequence>();
  GeoOrigin origin;
  origin.latitude = real_argument("origin latitude", items[0], 0.0, true, false, true);
  origin.longitude = real_argument("origin longitude", items[1], 0.0, true, false, true);
  if (py::len(items) == 3)
    origin.altitude = real_argument("origin altitude", items[2], 0.0, true, false, true);
  validate(origin, "origin");
  return origin;
}

std::string outcome_repr(const Outcome& o) {
  std::string text = "Outcome(escapes=" + std::to_string(o.escapes) + ", distance=";
  text += std::isfinite(o.distance) ? std::string(py::repr(py::float_(o.distance))) : "inf";
  return text + ")";
}

}  // namespace

void bind_results(py::module_& m) {
  py::class_<Outcome>(m, "Outcome", R"doc(
The value of a game (docs/model.md §2): `escapes`, then `distance`, the closest capture's
distance from the safe house (math.inf when no evader is captured). Games rank by fewer
escapes first, then the larger distance: `a.better_than(b)`, or compare with < and >.)doc")
      .def(py::init([](int escapes, double distance) {
             return Outcome{escapes, distance};
           }),
           py::arg("escapes"), py::arg("distance") = std::numeric_limits<double>::infinity())
      .def_readonly("escapes", &Outcome::escapes)
      .def_readonly("distance", &Outcome::distance)
      .def("better_than", &Outcome::better_than, py::arg("other"))
      .def("__lt__", [](const Outcome& a, const Outcome& b) { return b.better_than(a); })
      .def("__gt__", [](const Outcome& a, const Outcome& b) { return a.better_than(b); })
      .def("__eq__",
           [](const Outcome& a, const py::object& b) {
             return py::isinstance<Outcome>(b) && a == b.cast<Outcome>();
           })
      .def("__hash__",
           [](const Outcome& o) { return py::hash(py::make_tuple(o.escapes, o.distance)); })
      .def("__repr__", &outcome_repr);

  const py::object namedtuple = py::module_::import("collections").attr("namedtuple");
  m.attr("Capture") = namedtuple("Capture", "evader time point distance knife_edge");
  m.attr("Escape") = namedtuple("Escape", "evader time point reason");
  m.attr("Progress") = namedtuple("Progress", "nodes seconds value improved");
  m.attr("MapGrid") = namedtuple("MapGrid", "x y escapes distance");
  m.attr("Capture").attr("__module__") = "sentinel";
  m.attr("Escape").attr("__module__") = "sentinel";
  m.attr("Progress").attr("__module__") = "sentinel";
  m.attr("MapGrid").attr("__module__") = "sentinel";

  py::class_<PyResult, std::shared_ptr<PyResult>> result(m, "Result", R"doc(
What every method returns (value, simulate, plan, optimize, run, map): the document the CLI's
--json writes for the same call (docs/json.md), `to_json()` byte for byte. Its small fields
are attributes or `result["member"]`; its trajectory is read-only NumPy views of the samples
(`result.trajectory.t`, `.pursuer`, `.evaders`), never copied.)doc");
  result
      .def_static("from_json", &result_from_json, py::arg("source"),
                  "A result from its JSON text (or dict), as `sentinel ... --json` wrote it.")
      .def_static(
          "load",
          [](const py::object& path) {
            const std::string name = path_text(path);
            return result_from_text(read_text_file(name, "result", kMaxResultBytes), name);
          },
          py::arg("path"), "Reads a result file (`sentinel ... --json --out FILE`).")
      .def(
          "to_json",
          [](const PyResult& r, const py::object& indent) {
            return r.document().dump(indent.is_none() ? -1 : indent.cast<int>());
          },
          py::arg("indent") = py::none(),
          "The CLI's JSON for this result (its --json output without the final newline).")
      .def("to_dict", [](const PyResult& r) { return to_python(r.document()); })
      .def(
          "save",
          [](const PyResult& r, const py::object& path) {
            write_output("path", path_text(path), r.document().dump() + "\n");
          },
          py::arg("path"), "Writes to_json() and a newline, as `--json --out FILE` does.")
      .def_property_readonly("kind", &PyResult::kind,
                             "value, simulation, plan, optimization, run or map")
      .def_property_readonly(
          "method",
          [](const PyResult& r) -> py::object {
            if (!r.read() || r.read()->result.method.empty()) return py::none();
            return py::str(r.read()->result.method);
          },
          "tree, collocation, policy or file: the method whose path it is (None: no path)")
      .def_property_readonly(
          "value",
          [](const PyResult& r) -> py::object {
            if (!r.read() || !r.read()->has_flight) return py::none();
            return py::cast(r.read()->result.flight.value);
          },
          "The game's Outcome (a map: None; see grid)")
      .def_property_readonly(
          "order",
          [](const PyResult& r) -> py::object {
            if (!r.read()) return py::none();
            return py::cast(r.read()->result.flight.order);
          },
          "Every evader once: the chase order, which a replay follows (who was caught when: "
          "to_json()['capture_order'], each capture's 'chasing' and 'incidental')")
      .def_property_readonly(
          "exact",
          [](const PyResult& r) -> py::object {
            if (!r.read() || !r.read()->result.flight.exact) return py::none();
            return py::bool_(*r.read()->result.flight.exact);
          },
          "Whether V proved the policy's order best (None: the order was given)")
      .def_property_readonly("warnings",
                             [](const PyResult& r) -> py::object {
                               if (!r.read()) return field_or_none(r, "warnings");
                               return py::cast(r.read()->warnings);
                             })
      .def_property_readonly(
          "scenario",
          [](const PyResult& r) -> py::object {
            if (r.map()) return py::cast(PyScenario{r.map()->scenario, std::nullopt});
            if (!r.read() || !r.read()->scenario) return py::none();
            return py::cast(PyScenario{*r.read()->scenario, std::nullopt});
          },
          "The Scenario the result was computed for")
      .def_property_readonly(
          "captures",
          [m](const PyResult& r) {
            py::list out;
            if (!r.read()) return out;
            for (const CaptureEvent& c : r.read()->result.flight.captures)
              out.append(
                  m.attr("Capture")(c.evader, c.time, tuple_of(c.point), c.distance, c.knife_edge));
            return out;
          },
          "Capture(evader, time, point, distance, knife_edge) for each capture, by time")
      .def_property_readonly(
          "escapes",
          [m](const PyResult& r) {
            py::list out;
            if (!r.read()) return out;
            for (const EscapeEvent& e : r.read()->result.flight.escape_events)
              out.append(m.attr("Escape")(e.evader, e.time, tuple_of(e.point),
                                          escape_reason_name(e.reason)));
            return out;
          },
          "Escape(evader, time, point, reason) for each escape (reason: safe_house or "
          "time_limit)")
      .def_property_readonly(
          "waypoints",
          [](const PyResult& r) -> py::object {
            if (!r.read() || !r.read()->has_path) return py::none();
            const std::vector<Vec2> points = all_waypoints(r.read()->result.legs);
            py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
            for (std::size_t k = 0; k < points.size(); ++k) {
              out.mutable_at(static_cast<py::ssize_t>(k), 0) = points[k].x();
              out.mutable_at(static_cast<py::ssize_t>(k), 1) = points[k].y();
            }
            return out;
          },
          "The pursuer's path: every leg's waypoints, a (k, 2) float64 array (None: no path)")
      .def_property_readonly(
          "trajectory",
          [](const py::object& self) -> py::object {
            const PyResult& r = self.cast<const PyResult&>();
            if (!r.has_trajectory()) return py::none();
            const auto n = static_cast<py::ssize_t>(r.samples());
            py::object tr = py::module_::import("types").attr("SimpleNamespace")(
                py::arg("t") = view(r.times(), {n}, self),
                py::arg("pursuer") = view(r.pursuer(), {n, 2}, self),
                py::arg("heading") = r.heading().empty() ? py::object(py::none())
                                                         : py::object(view(r.heading(), {n}, self)),
                py::arg("evaders") =
                    view(r.evaders(), {static_cast<py::ssize_t>(r.evader_count()), n, 2}, self));
            return tr;
          },
          "Every player at every sample: t (n,), pursuer (n, 2), heading (n,) of a vehicle "
          "(None for a point pursuer), evaders (m, n, 2), float64, read-only views of the "
          "result's own samples (their .base is the Result)")
      .def_property_readonly(
          "grid",
          [m](const PyResult& r) -> py::object {
            if (!r.map()) return py::none();
            const FeasibilityMap& map = *r.map();
            const auto columns = static_cast<py::ssize_t>(map.settings.columns),
                       rows = static_cast<py::ssize_t>(map.settings.rows);
            py::array_t<double> x(columns), y(rows), distance({rows, columns});
            py::array_t<std::int64_t> escapes({rows, columns});
            for (py::ssize_t row = 0; row < rows; ++row)
              for (py::ssize_t column = 0; column < columns; ++column) {
                const MapCell& cell =
                    map.at(static_cast<std::size_t>(column), static_cast<std::size_t>(row));
                if (row == 0) x.mutable_at(column) = cell.at.x();
                if (column == 0) y.mutable_at(row) = cell.at.y();
                escapes.mutable_at(row, column) = cell.outcome ? cell.outcome->escapes : -1;
                distance.mutable_at(row, column) =
                    cell.outcome && std::isfinite(cell.outcome->distance) ? cell.outcome->distance
                                                                          : std::nan("");
              }
            return m.attr("MapGrid")(x, y, escapes, distance);
          },
          "A map's cells as arrays: x (columns,), y (rows,) — the starts or the parameter "
          "values — and escapes (rows, columns; -1 outside the model) and distance (rows, "
          "columns; NaN without a capture), row 0 at the bottom")
      .def(
          "__getitem__",
          [](const PyResult& r, const std::string& key) -> py::object {
            if (key == "trajectory" && r.has_trajectory())
              return to_python(r.document().at("trajectory"));
            const auto it = r.fields().find(key);
            if (it == r.fields().end()) throw py::key_error(key);
            return to_python(*it);
          },
          py::arg("member"), "A member of the JSON document, as Python objects")
      .def("__contains__",
           [](const PyResult& r, const std::string& key) {
             return r.fields().contains(key) || (key == "trajectory" && r.has_trajectory());
           })
      .def("keys",
           [](const PyResult& r) {
             std::vector<std::string> keys;
             for (const auto& [key, value] : r.fields().items()) keys.push_back(key);
             if (r.has_trajectory()) keys.push_back("trajectory");
             std::sort(keys.begin(), keys.end());
             return keys;
           })
      .def(
          "html",
          [](const PyResult& r, const py::object& path) {
            const std::string name = path_text(path);
            check_output_path("path", name);  // before the page is built, as the CLI's claim
            write_output("path", name, viewer_html(r.document()));
          },
          py::arg("path"), "Writes the animated viewer (as `sentinel plot --html`)")
      // Pickled as its JSON, so that results cross multiprocessing's process boundaries.
      .def(py::pickle([](const PyResult& r) { return r.document().dump(); },
                      [](const std::string& text) {
                        return std::make_shared<PyResult>(parse_json_text(text, "pickled result"));
                      }))
      .def("__repr__", [](const PyResult& r) {
        std::string text = "<sentinel.Result " + r.kind();
        if (r.read() && r.read()->has_flight)
          text += ": " + outcome_repr(r.read()->result.flight.value);
        return text + ">";
      });

  // Bound by its Parameters, and so without pybind11's signature (see bind_methods).
  py::options options;
  options.disable_function_signatures();
  result.def(
      "figure",
      [](const PyResult& r, const py::args& args, const py::kwargs& kwargs) {
        const auto a = figure_parameters().bind(args, kwargs);
        const std::string name = path_text(a["path"]);
        const nlohmann::json j = r.document();
        FigureOptions options;
        options.kind = !given(a["kind"])
                           ? default_figure_kind(j)
                           : parse_figure_kind(text_argument("kind", a["kind"]), "kind");
        // 0 (or None): the kind's own size; otherwise the range `sentinel plot` allows.
        const auto size = [&](const char* keyword) {
          const py::object& value = a[keyword];
          if (!given(value) || (PyLong_Check(value.ptr()) && !PyBool_Check(value.ptr()) &&
                                value.cast<py::int_>().equal(py::int_(0))))
            return 0;
          return static_cast<int>(whole_argument(keyword, value, 16, 20000));
        };
        options.width = size("width");
        options.height = size("height");
        options.output_field = "path";
        nlohmann::json other;
        if (given(a["compare"])) {
          if (!py::isinstance<PyResult>(a["compare"]))
            throw InputError("compare", std::string(py::repr(a["compare"])).substr(0, 60),
                             "must be a sentinel.Result");
          other = a["compare"].cast<const PyResult&>().document();
          options.compare = &other;
        }
        if (given(a["label"])) options.label = text_argument("label", a["label"]);
        if (given(a["compare_label"]))
          options.compare_label = text_argument("compare_label", a["compare_label"]);
        try {
          py::gil_scoped_release unlocked;
          render_figure(j, name, options);
        } catch (const InputError& e) {
          // Cairo says "error while writing to output stream" for a file it cannot create;
          // the CLI says why, having checked the path as it claimed it.
          if (e.field() == "path" && e.rule().rfind("cannot be written", 0) == 0)
            check_output_path("path", name);
          throw;
        }
      },
      figure_parameters()
          .doc("Draws the result as `sentinel plot` does (.svg, .png or .pdf; kind: plan, tree, "
               "progression, comparison (with compare=), convergence, timeseries, feasibility)")
          .c_str());
  result.def(
      "export",
      [](const PyResult& r, const py::args& args, const py::kwargs& kwargs) {
        const auto a = export_parameters().bind(args, kwargs);
        const std::string name = path_text(a["path"]);
        ExportOptions options;
        options.format = parse_export_format("format", text_argument("format", a["format"]));
        if (given(a["origin"])) options.origin = origin_argument(a["origin"]);
        options.evaders = given(a["evaders"]) && bool_argument("evaders", a["evaders"]);
        if (given(a["altitude"]))
          options.altitude = real_argument("altitude", a["altitude"], 0.0, false);
        if (given(a["tolerance"]))
          options.tolerance = real_argument("tolerance", a["tolerance"], 0.0, false);
        const std::vector<std::pair<std::string, std::string>> names{
            {"export.origin", "origin"},
            {"export.evaders", "evaders"},
            {"export.altitude", "altitude"},
            {"export.tolerance", "tolerance"}};
        try {
          validate_export_options(options);
        } catch (const InputError& e) {
          throw in_argument_terms(e, names);
        }
        if (r.kind() == "map")
          throw InputError("result", "map", "has no path to export (a map: result.grid)");
        check_output_path("path", name);
        const nlohmann::json j = r.document();
        const ResultDocument document =
            read_result(JsonField::root(j, "the result", "Result.export"),
                        {.scenario = true, .flight = true, .path = false});
        write_output("path", name, export_result(document, options));
      },
      export_parameters()
          .doc("Writes the result's paths as `sentinel export` does (docs/export.md): format "
               "csv, geojson or qgc; origin=(latitude, longitude[, altitude]) places the arena "
               "on the Earth (x east, y north), required for geojson and qgc")
          .c_str());
}

}  // namespace sentinel::python
