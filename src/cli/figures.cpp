// Checks shared by the commands that draw figures.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "commands.hpp"
#include "sentinel/error.hpp"
#include "sentinel/io.hpp"

namespace sentinel::cli {

void check_figure_path(const std::string& flag, const std::string& path) {
  // Checked before any work, so that a typo costs nothing and nothing is written.
  const std::string extension = lowercase_extension(path);
  if (extension != ".svg" && extension != ".png" && extension != ".pdf")
    throw InputError(flag, path, "must end in .svg, .png or .pdf");
}

}  // namespace sentinel::cli
