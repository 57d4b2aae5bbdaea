// Writes the inputs of the whole-process benchmark (tools/bench/check_process.sh) into a folder:
//   big.setplay   ~5 MB of generated setplays covering every construct (seed 2026)
//   big.json      the JSON form of the same setplays, for the nlohmann yardstick
//   many.setplay  1 M one-step setplays (~50 MB): the model's cost per node
//   parens.setplay 60 MB of `(a) `: the token level's cost per token
// Figures, not tests: nothing here checks a result.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay_generator.hpp"

namespace {

bool write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out.flush());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_bench_inputs FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  const std::string big = setplay::testgen::generate_setplay_file(2026, 5u << 20);
  const setplay::ParseResult parsed = setplay::parse(big);
  if (setplay::has_errors(parsed.diagnostics)) {
    std::cerr << "make_bench_inputs: the generated file does not parse\n";
    return 1;
  }
  std::string many;
  many.reserve(52u << 20);
  for (int i = 0; i < 1'000'000; ++i)
    many += "(setplay :name s" + std::to_string(i) + " :steps (seq (step :id 0)))\n";
  std::string parens;
  parens.reserve(60'000'000);
  while (parens.size() < 60'000'000) parens += "(a) ";
  const bool ok = write(folder + "/big.setplay", big) &&
                  write(folder + "/big.json", setplay::to_json(parsed.document).dump()) &&
                  write(folder + "/many.setplay", many) && write(folder + "/parens.setplay", parens);
  if (!ok) std::cerr << "make_bench_inputs: cannot write into " << folder << '\n';
  return ok ? 0 : 1;
}
