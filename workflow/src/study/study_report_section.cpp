#include "study_report_section.hpp"

namespace talus {
namespace {

void make_absolute(YAML::Node node, const std::filesystem::path& folder) {
  if (!node || !node.IsScalar()) return;
  const std::filesystem::path given = node.Scalar();
  if (!given.is_absolute()) node = std::filesystem::absolute(folder / given).lexically_normal().string();
}

}  // namespace

std::string report_section_text(const YAML::Node& section, const std::filesystem::path& study_folder) {
  YAML::Node copy = YAML::Clone(section);
  if (copy.IsMap() && copy["plots"] && copy["plots"].IsSequence()) {
    for (std::size_t k = 0; k < copy["plots"].size(); ++k) {
      YAML::Node plot = copy["plots"][k];
      if (!plot.IsMap()) continue;
      if (plot["corridor"] && plot["corridor"].IsMap()) {
        make_absolute(plot["corridor"]["lower"], study_folder);
        make_absolute(plot["corridor"]["upper"], study_folder);
      }
      make_absolute(plot["reference"], study_folder);
    }
  }
  YAML::Node document;
  document["report"] = copy;
  YAML::Emitter emitter;
  emitter << document;
  return std::string(emitter.c_str()) + "\n";
}

}  // namespace talus
