#include "aerobat/io/coefficients.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>

namespace aerobat::io {

namespace {

std::string hex(std::uint64_t v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

const aero::PlateCoefficients* find(const std::vector<aero::PlateCoefficients>& plates, geometry::PlateKind kind) {
  for (const auto& p : plates) {
    if (p.plate == kind) return &p;
  }
  return nullptr;
}

void emit_plate(YAML::Emitter& y, const aero::PlateCoefficients& p) {
  y << YAML::BeginMap;
  y << YAML::Key << "area_m2" << YAML::Value << p.area_m2;
  y << YAML::Key << "span_m" << YAML::Value << p.span_m;
  y << YAML::Key << "k_CL" << YAML::Value << p.fit.k_closed_form << YAML::Comment("C_L = k sin 2a, eq. A.46");
  y << YAML::Key << "k_CL_least_squares" << YAML::Value << p.fit.k_least_squares;
  y << YAML::Key << "k_CL_standard_error" << YAML::Value << p.fit.k_standard_error;
  y << YAML::Key << "fit_rms_residual" << YAML::Value << p.fit.rms_residual;
  y << YAML::Key << "fit_angles" << YAML::Value << p.fit.angles;
  y << YAML::Key << "angles_resolution_dependent" << YAML::Value << p.angles_flagged;
  y << YAML::Key << "angles_unconverged" << YAML::Value << p.angles_unconverged;
  y << YAML::Key << "k_F" << YAML::Value << p.k_F << YAML::Comment("C_F = k_F sin a, k_F = 2 k");
  y << YAML::Key << "K_total_kg_m" << YAML::Value << p.K_total_kg_m;
  y << YAML::Key << "K_out_of_wake_kg_m" << YAML::Value << p.K_out_wake_kg_m;
  y << YAML::Key << "K_in_wake_kg_m" << YAML::Value << p.K_in_wake_kg_m;
  y << YAML::Key << "strips" << YAML::Value << YAML::BeginSeq;
  for (const aero::Strip& s : p.strips) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "surface" << YAML::Value << s.surface;
    y << YAML::Key << "span_m" << YAML::Value << s.span_m;
    y << YAML::Key << "width_m" << YAML::Value << s.width_m;
    y << YAML::Key << "chord_m" << YAML::Value << s.chord_m;
    y << YAML::Key << "x_quarter_chord_m" << YAML::Value << s.x_quarter_chord_m;
    y << YAML::Key << "offset_m" << YAML::Value << s.offset_m;
    y << YAML::Key << "k_F" << YAML::Value << s.k_F;
    y << YAML::Key << "wake_fraction" << YAML::Value << s.wake_fraction;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::EndMap;
}

}  // namespace

std::string coefficients_yaml(const geometry::Planform& planform, const std::vector<aero::PlateCoefficients>& plates,
                              const FitProvenance& provenance) {
  YAML::Emitter y;
  y.SetDoublePrecision(12);
  y << YAML::Comment("aerobat coefficients file (docs/coefficients-format.md); written by `aerobat fit`");
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << "aerobat-coefficients/1";
  y << YAML::Key << "planform" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "aircraft" << YAML::Value << planform.name;
  y << YAML::Key << "file" << YAML::Value << planform.source_file;
  y << YAML::Key << "fingerprint" << YAML::Value << hex(planform.fingerprint());
  y << YAML::EndMap;
  y << YAML::Key << "air_density_kg_m3" << YAML::Value << planform.air_density_kg_m3;
  y << YAML::Key << "solver" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << provenance.solver;
  y << YAML::Key << "stations" << YAML::Value << provenance.stations;
  y << YAML::Key << "section_law" << YAML::Value << provenance.section_law;
  y << YAML::Key << "alpha_deg" << YAML::Value << YAML::Flow << YAML::BeginSeq << provenance.alpha_start_deg
    << provenance.alpha_stop_deg << provenance.alpha_step_deg << YAML::EndSeq;
  y << YAML::EndMap;

  const auto* h = find(plates, geometry::PlateKind::kHorizontal);
  const auto* v = find(plates, geometry::PlateKind::kVertical);
  y << YAML::Key << "simple_model" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "k_h_kg_m" << YAML::Value << (h ? h->K_out_wake_kg_m : 0.0) << YAML::Comment("eq. 2.11");
  y << YAML::Key << "k_hp_kg_m" << YAML::Value << (h ? h->K_in_wake_kg_m : 0.0);
  y << YAML::Key << "k_v_kg_m" << YAML::Value << (v ? v->K_out_wake_kg_m : 0.0) << YAML::Comment("eq. 2.12");
  y << YAML::Key << "k_vp_kg_m" << YAML::Value << (v ? v->K_in_wake_kg_m : 0.0);
  y << YAML::EndMap;

  y << YAML::Key << "plates" << YAML::Value << YAML::BeginMap;
  for (const auto& p : plates) {
    y << YAML::Key << geometry::to_string(p.plate) << YAML::Value;
    emit_plate(y, p);
  }
  y << YAML::EndMap;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace aerobat::io
