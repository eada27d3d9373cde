// The valgus angle's landmarks from de Leva (1996) segment lengths; see knee_landmarks.hpp.
#include "knee_landmarks.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace talus::knee {

namespace {

// de Leva P. (1996) Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters. J Biomech
// 29(9):1223-1230, Table 4: the segment lengths are those of the male reference subject of
// stature 1741 mm; the data file's header says to scale them by the stature ratio.
constexpr double deleva_male_reference_stature = 1741.0;  // mm

/// The male segment length (column M_length_mm) of `segment` in the de Leva file.
double male_segment_length(const std::string& path, const std::string& segment) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read the de Leva segment lengths " + path +
                             " (give the file with --anthropometry)");
  std::string line;
  int line_number = 0;
  int length_column = -1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    if (length_column < 0) {  // the header row
      for (size_t c = 0; c < fields.size(); ++c)
        if (fields[c] == "M_length_mm") length_column = static_cast<int>(c);
      if (length_column < 0)
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": no column M_length_mm");
      continue;
    }
    if (fields.empty() || fields[0] != segment) continue;
    const auto column = static_cast<size_t>(length_column);
    char* end = nullptr;
    const double length = column < fields.size() ? std::strtod(fields[column].c_str(), &end) : 0.0;
    if (column >= fields.size() || end == fields[column].c_str() || !(length > 0.0))
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": segment '" + segment +
                               "': M_length_mm is not a positive number");
    return length;
  }
  throw std::runtime_error(path + ": no row for the segment '" + segment + "'");
}

}  // namespace

AngleLandmarks angle_landmarks(const KneeParameters& p, const std::string& deleva_csv) {
  if (!(p.stature > 0.0)) throw std::runtime_error("--param stature: a positive length in mm");
  const double scale = p.stature / deleva_male_reference_stature;
  AngleLandmarks landmarks;
  landmarks.thigh_length = scale * male_segment_length(deleva_csv, "thigh");  // hip jc - knee jc
  landmarks.shank_length = scale * male_segment_length(deleva_csv, "shank");  // knee jc - lat. malleolus
  // F: the epicondyle midpoint, 26 mm proximal to the joint line (ASSUMPTION, as the MCL's
  // femoral insertion beside the medial epicondyle, knee_ligaments.cpp).
  landmarks.f_point = -26.0;
  // The knee joint centre, from which de Leva's thigh and shank lengths run, is taken at F
  // (ASSUMPTION: the epicondyle midpoint is the usual femoral origin of knee joint coordinate
  // systems, and F is the vertex of the valgus angle). Mid-femur is half the thigh proximal to
  // it, mid-tibia half the shank distal to it.
  landmarks.mid_femur = landmarks.f_point - 0.5 * landmarks.thigh_length;
  landmarks.mid_tibia = landmarks.f_point + 0.5 * landmarks.shank_length;
  return landmarks;
}

}  // namespace talus::knee
