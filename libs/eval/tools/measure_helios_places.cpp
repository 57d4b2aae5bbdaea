// setplay-measure-helios-places: where helios-base's players stand for the ball at each
// point of a grid, at our free kick and in play, measured in a real rcssserver
// (docs/calibration.md, "helios-base's places"). tools/scripts/record-calibration.sh --places
// runs it and adds the commits; the preview reads the result from
// libs/preview/data/helios_places.json.
//   setplay-measure-helios-places --out FILE [--x-step M] [--y-step M] [--repeat N]
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "setplay/eval/rcss.hpp"

namespace rcss = setplay::eval::rcss;

namespace {
int usage(int code) {
  (code ? std::cerr : std::cout) << "usage: setplay-measure-helios-places --out FILE [--x-step M] [--y-step M] [--repeat N]\n"
                                    "  Measures helios-base's places in rcssserver (tools/scripts/setup-rcss.sh builds it)\n"
                                    "  on a grid over the whole field: x every M m (7.5), y every M m (8.5); each\n"
                                    "  point walked to forwards and backwards N times (1), the places averaged.\n";
  return code;
}

std::vector<double> steps(double from, double to, double step) {
  std::vector<double> out;
  for (int k = 0; from + k * step <= to + 1e-9; ++k) out.push_back(from + k * step);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  std::string out;
  double x_step = 7.5, y_step = 8.5;
  int repeat = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") return usage(0);
    if (i + 1 >= argc) return usage(2);
    const std::string value = argv[++i];
    if (arg == "--out") out = value;
    else if (arg == "--x-step") x_step = std::atof(value.c_str());
    else if (arg == "--y-step") y_step = std::atof(value.c_str());
    else if (arg == "--repeat") repeat = std::atoi(value.c_str());
    else return usage(2);
  }
  if (out.empty() || !(x_step >= 1) || !(y_step >= 1) || repeat < 1 || repeat > 20) return usage(2);
  auto stack = rcss::find_stack("");
  if (!stack) {
    std::cerr << "setplay-measure-helios-places: " << stack.error().message << '\n';
    return 1;
  }
  auto folder = rcss::make_work_folder();
  if (!folder) {
    std::cerr << "setplay-measure-helios-places: " << folder.error().message << '\n';
    return 1;
  }
  rcss::Options options;
  options.stack = *stack;
  options.work_dir = *folder;
  rcss::PlacesGrid grid{steps(-52.5, 52.5, x_step), steps(-34, 34, y_step)};
  grid.repeats = static_cast<std::uint32_t>(repeat);
  auto places = rcss::measure_helios_places(options, grid);
  if (!places) {
    std::cerr << "setplay-measure-helios-places: " << setplay::describe(places.error()) << '\n';
    return 1;
  }
  std::error_code ec;
  std::filesystem::remove_all(*folder, ec);
  std::ofstream file(out);
  file << places->dump() << '\n';
  if (!file) {
    std::cerr << "setplay-measure-helios-places: " << out << ": cannot write\n";
    return 1;
  }
  return 0;
}
