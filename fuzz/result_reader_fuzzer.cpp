// Fuzz target: the readers of Sentinel's own results. `simulate --waypoints` and `run --plan`
// read a result's scenario, order and legs (read_path_document); `plot` and the viewer
// read its scenario, trajectory, captures and tree (figure_layout, viewer_html). Bad input is
// an InputError naming the field, never a crash; what they accept is flown as simulate flies
// it, and the replay's numbers are finite.
#include <cstdint>

#include "cli/commands.hpp"
#include "fuzz/fuzz_support.hpp"
#include "sentinel/error.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/plot.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sentinel;
  const std::string text = fuzz::text_of(data, size);
  try {
    const ResultDocument file = read_path_document(parse_json_text(text, "fuzz"), "fuzz");
    if (file.scenario) {
      const Scenario& sc = *file.scenario;
      const Result replay = path_result(sc, file, "");
      fuzz::require_finite(result_to_json(sc, replay, "simulation"), "the replay");
    }
  } catch (const InputError&) {
  }
  nlohmann::json result;
  try {
    result = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  try {
    FigureOptions options;
    options.kind = default_figure_kind(result);
    (void)figure_layout(result, options, 0);
  } catch (const InputError&) {
  }
  try {
    (void)viewer_html(result);
  } catch (const InputError&) {
  }
  return 0;
}
