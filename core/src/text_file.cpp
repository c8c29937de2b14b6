/// \file text_file.cpp

#include <fstream>
#include <sstream>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/text_file.hpp>

namespace isopeel {

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open " + std::string(what));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": cannot read " + std::string(what));
  return std::move(text).str();
}

}  // namespace isopeel
