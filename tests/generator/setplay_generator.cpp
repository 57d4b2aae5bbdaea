#include "setplay_generator.hpp"

namespace setplay::testgen {

// Placeholder until the generator lands: keeps the target linkable.
Setplay generate_setplay(std::uint64_t, const GeneratorOptions&) { return {}; }
Document generate_document(std::uint64_t, const GeneratorOptions&) { return {}; }
std::string generate_setplay_file(std::uint64_t, std::size_t) { return {}; }

}  // namespace setplay::testgen
