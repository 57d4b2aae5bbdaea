// The yardstick of tools/bench/check_process.sh: a whole process that reads a JSON file and
// builds nlohmann's DOM of it (not even our model), then exits. Exit 1 on bad JSON.
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: json_parse_process FILE\n";
    return 2;
  }
  // Read in one call, as `setplay check` reads: the yardstick is the JSON parse.
  std::ifstream in(argv[1], std::ios::binary | std::ios::ate);
  if (!in) {
    std::cerr << "json_parse_process: cannot open " << argv[1] << '\n';
    return 1;
  }
  std::string text(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  return json.is_discarded() ? 1 : 0;
}
