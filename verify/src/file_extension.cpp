/// \file file_extension.cpp

#include <algorithm>
#include <cctype>

#include <isopeel/verify/file_extension.hpp>

namespace isopeel::verify {

std::string lower_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace isopeel::verify
