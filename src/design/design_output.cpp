// JSON and CSV of a design run (design_output.hpp).
#include "design/design_output.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <optional>

#include "design/recommend.hpp"
#include "design/uncertainty.hpp"
#include "json/document.hpp"
#include "model/units.hpp"

namespace chanfrac::design {
namespace {

using json = nlohmann::ordered_json;
using chanfrac::json::number;

double um2cm(double K) { return units::um2_cm_from_m3(K); }
double mdft(double K) { return units::mD_ft_from_m3(K); }
double minutes(double s) { return s / units::minute; }

json point_json(const CurvePoint& p, double K_star, const OutUnits& u) {
  return {{"tau", number(p.tau)},
          {"porosity", number(p.porosity)},
          {u.small_key("channel_aperture"), number(u.small(p.aperture_m))},
          {"K_um2_cm", number(um2cm(p.k.K))},
          {"K_mD_ft", number(mdft(p.k.K))},
          {"K_over_K_star", number(p.k.K / K_star)},
          {"bond_failure_fraction", number(p.bond_failure_fraction)},
          {"height_retention", number(p.height_retention)},
          {"extrapolated", p.extrapolated}};
}

json production_point_json(const ProductionPoint& p, const OutUnits& u) {
  return {{"label", p.label},
          {"tau", number(p.tau)},
          {"K_um2_cm", number(um2cm(p.K_m3))},
          {"K_mD_ft", number(mdft(p.K_m3))},
          {"F_CD", number(p.fcd)},
          {u.length_key("effective_wellbore_radius"), number(u.length(p.rw.radius))},
          {"folds_of_increase", number(p.folds)}};
}

json production_json(const ProductionEstimate& e, const OutUnits& u) {
  json channel = json::array();
  for (const auto& p : e.channel) channel.push_back(production_point_json(p, u));
  return {{"permeability_mD", number(e.permeability_m2 / units::millidarcy)},
          {u.length_key("half_length"), number(u.length(e.half_length_m))},
          {"half_length_basis", e.half_length_basis},
          {u.length_key("drainage_radius"), number(u.length(e.drainage.drainage_radius))},
          {u.length_key("wellbore_radius"), number(u.length(e.drainage.wellbore_radius))},
          {"reference_tau", number(e.reference_tau)},
          {"channel", std::move(channel)},
          {"conventional", production_point_json(e.conventional_point, u)},
          {"conventional_source", e.conventional.from_table ? "table" : "analytical fallback"},
          {"conventional_note", e.conventional.note},
          {u.conc_key("conventional_areal_mass"), number(u.conc(e.conventional.areal_mass_kg_m2))},
          {"conventional_porosity", number(e.conventional.porosity)},
          {u.small_key("conventional_thickness"), number(u.small(e.conventional.thickness_m))}};
}

json well_json(const wells::Well& w, const Result& r, const OutUnits& u) {
  json j = {{"id", w.id},
            {"line", w.line},
            {"type", w.fracturing_type},
            {"mesh", r.conditions.mesh},
            {u.conc_key("concentration"), number(u.conc(r.conditions.concentration_kg_m2))},
            {"concentration_default", r.default_concentration},
            {u.stress_key("sigma"), number(u.stress(r.conditions.stress_Pa))},
            {u.modulus_key("E"), number(u.modulus(r.conditions.modulus_Pa))},
            {"lambda", number(r.lambda)},
            {"tau_star", number(r.tau_star)},
            {"K_star_um2_cm", number(um2cm(r.K_star_m3))},
            {"K_star_mD_ft", number(mdft(r.K_star_m3))},
            {"band_lo", number(r.band_lo)},
            {"band_hi", number(r.band_hi)},
            {"band_lo_clipped", r.band_lo_at_table_edge},
            {"band_hi_clipped", r.band_hi_at_table_edge},
            {"tau_recommended", number(r.tau_recommended)},
            {"recommendation_rule", r.recommendation_rule},
            {"recommendation_reason", r.recommendation_reason},
            {"extrapolated", r.extrapolated}};
  if (const auto& unc = r.uncertainty) {
    auto pair = [](const Interval& i, double scale = 1.0) {
      return json{number(i.lo * scale), number(i.hi * scale)};
    };
    j["tau_star_interval"] = pair(unc->tau_star);
    j["band_lo_interval"] = pair(unc->band_lo);
    j["band_hi_interval"] = pair(unc->band_hi);
    j["K_star_interval_um2_cm"] = pair(unc->K_star_m3, um2cm(1.0));
    j["K_star_interval_mD_ft"] = pair(unc->K_star_m3, mdft(1.0));
    j["uncertainty"] = {{"method", unc->method},
                        {"replicates", unc->replicates},
                        {"coverage", number(unc->coverage)},
                        {"seed_spread_available", unc->spread_available}};
  }
  json at = {{"band_lo", point_json(r.at_lo, r.K_star_m3, u)},
             {"tau_star", point_json(r.at_star, r.K_star_m3, u)},
             {"recommended", point_json(r.at_recommended, r.K_star_m3, u)},
             {"band_hi", point_json(r.at_hi, r.K_star_m3, u)}};
  if (r.at_pumped) at["pumped"] = point_json(*r.at_pumped, r.K_star_m3, u);
  j["at"] = std::move(at);
  j["tau_pumped"] = r.tau_pumped ? number(*r.tau_pumped) : json(nullptr);
  j["pumped_in_band"] = r.pumped_in_band ? json(*r.pumped_in_band) : json(nullptr);
  j["recommended_at_pumped_period"] = nullptr;
  if (const auto& pp = r.at_pumped_period) {
    j["recommended_at_pumped_period"] = {{"t_p_min", number(minutes(pp->t_p_s))},
                                         {"t_f_min", number(minutes(pp->t_f_s))},
                                         {"period_min", number(minutes(pp->t_tot_s))}};
  }
  j["schedule"] = nullptr;
  if (const auto& s = r.schedule) {
    j["schedule"] = {{"tau", number(s->tau)},
                     {"r_over_l", number(s->r_over_l)},
                     {u.small_key("pillar_radius"), number(u.small(s->pillar_radius_m))},
                     {u.small_key("spacing"), number(u.small(s->spacing_m))},
                     {"t_p_s", number(s->t_p_s)},
                     {"t_f_s", number(s->t_f_s)},
                     {"period_s", number(s->t_tot_s)}};
  }
  j[u.stress_key("sigma_hmin")] = number(u.stress(r.min_horizontal_stress_Pa));
  j[u.stress_key("bottomhole_flowing_pressure")] =
      r.flowing_pressure_Pa ? number(u.stress(*r.flowing_pressure_Pa)) : json(nullptr);
  j["stress_basis"] = r.stress_basis;
  j[u.stress_key("pore_pressure") + "_interval"] =
      r.pore_pressure_Pa
          ? json{number(u.stress(r.pore_pressure_Pa->lo)), number(u.stress(r.pore_pressure_Pa->hi))}
          : json(nullptr);
  j["production"] = r.production ? production_json(*r.production, u) : json(nullptr);
  j["production_ratio_channel_over_conventional"] =
      r.production ? number(r.production->ratio) : json(nullptr);
  json cycles = json::array();
  for (const PumpCycle& c : r.cycles) {
    cycles.push_back({{"cycle", c.label},
                      {"tau", number(c.tau)},
                      {"t_p_min", number(minutes(c.t_p_s))},
                      {"t_f_min", number(minutes(c.t_f_s))},
                      {"slurry_m3", number(c.slurry_m3)},
                      {"slurry_bbl", number(c.slurry_m3 / units::barrel)},
                      {"clean_m3", number(c.clean_m3)},
                      {"clean_bbl", number(c.clean_m3 / units::barrel)},
                      {"proppant_kg", number(c.proppant_kg)},
                      {"proppant_lb", number(c.proppant_kg / units::pound)}});
  }
  j["pump_cycles"] = std::move(cycles);
  json stages = json::array();
  for (const PumpStage& s : pump_stages(r.cycles)) {
    stages.push_back({{"cycle", s.cycle},
                      {"tau", number(s.tau)},
                      {"pulse", s.pulse},
                      {"minutes", number(minutes(s.duration_s))},
                      {"volume_m3", number(s.volume_m3)},
                      {"volume_bbl", number(s.volume_m3 / units::barrel)},
                      {"proppant_kg", number(s.proppant_kg)},
                      {"proppant_lb", number(s.proppant_kg / units::pound)}});
  }
  j["pump_stages"] = std::move(stages);
  j["pump_cycle_assumptions"] = r.cycle_assumptions;
  json curve = json::array();
  for (const CurvePoint& p : r.curve) {
    curve.push_back(
        {number(p.tau), number(um2cm(p.k.K)), number(p.bond_failure_fraction), number(p.height_retention)});
  }
  j["curve"] = std::move(curve);
  j["curve_columns"] = {"tau", "K_um2_cm", "bond_failure_fraction", "height_retention"};
  j["warnings"] = r.warnings;
  j["notes"] = r.notes;
  return j;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += '"';
    q += ch;
  }
  return q + "\"";
}

std::string opt_num(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

}  // namespace

json design_json_header(const DesignRun& run) {
  json doc = chanfrac::json::document(design_json_schema_version);
  doc["table"] = run.table_file;
  doc["band_fraction"] = number(run.band_fraction);
  doc["units"] = run.units.field ? "field" : "si";
  doc["recommendation_rule"] = run.recommendation_rule;
  doc["conventional_reference"] = run.table_has_conventional ? "table" : "analytical fallback";
  doc["conventional_reference_text"] = conventional_reference_text(run);
  return doc;
}

json design_json_well(const DesignedWell& d, const OutUnits& u) { return well_json(*d.well, d.result, u); }

json design_json_rejected(const RejectedWell& x) {
  return {{"line", x.line}, {"id", x.id}, {"column", x.column}, {"value", x.value}, {"message", x.message}};
}

std::string design_json(const DesignRun& run) {
  json doc = design_json_header(run);
  json wells = json::array();
  for (const DesignedWell& d : run.designed) wells.push_back(design_json_well(d, run.units));
  doc["wells"] = std::move(wells);
  json rejected = json::array();
  for (const RejectedWell& x : run.rejected) rejected.push_back(design_json_rejected(x));
  doc["rejected"] = std::move(rejected);
  return chanfrac::json::dump(doc);
}

std::string design_csv_header(const OutUnits& u) {
  return fmt::format(
      "id,type,line,mesh,{},concentration_default,{},{},lambda,tau_star,"
      "K_star_um2_cm,K_star_mD_ft,band_lo,band_hi,band_lo_clipped,band_hi_clipped,tau_recommended,"
      "bond_failure_fraction_at_star,bond_failure_fraction_at_recommended,height_retention_at_star,"
      "height_retention_at_recommended,tau_pumped,pumped_in_band,recommended_t_p_min,recommended_t_f_min,"
      "extrapolated,tau_star_lo,tau_star_hi,band_lo_lo,band_lo_hi,band_hi_lo,band_hi_hi,"
      "F_CD,F_CD_conventional,folds_of_increase,folds_of_increase_conventional,"
      "production_ratio_channel_over_conventional,conventional_source,warnings\n",
      u.conc_key("concentration"), u.stress_key("sigma"), u.modulus_key("E"));
}

std::string design_csv_row(const DesignedWell& d, const OutUnits& u) {
  const Result& r = d.result;
  std::string warnings;
  for (const auto& m : r.warnings) warnings += (warnings.empty() ? "" : " | ") + m;
  const auto& pp = r.at_pumped_period;
  const auto& un = r.uncertainty;
  auto iv = [&un](const Interval Uncertainty::*f, bool hi) {
    return un ? fmt::format("{}", hi ? ((*un).*f).hi : ((*un).*f).lo) : std::string();
  };
  std::string out = fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},", csv_cell(d.well->id),
      d.well->fracturing_type, d.well->line, r.conditions.mesh, u.conc(r.conditions.concentration_kg_m2),
      r.default_concentration ? 1 : 0, u.stress(r.conditions.stress_Pa), u.modulus(r.conditions.modulus_Pa),
      r.lambda, r.tau_star, um2cm(r.K_star_m3), mdft(r.K_star_m3), r.band_lo, r.band_hi,
      r.band_lo_at_table_edge ? 1 : 0, r.band_hi_at_table_edge ? 1 : 0, r.tau_recommended,
      r.at_star.bond_failure_fraction, r.at_recommended.bond_failure_fraction, r.at_star.height_retention,
      r.at_recommended.height_retention, opt_num(r.tau_pumped),
      r.pumped_in_band ? (*r.pumped_in_band ? "1" : "0") : "",
      pp ? fmt::format("{}", minutes(pp->t_p_s)) : "", pp ? fmt::format("{}", minutes(pp->t_f_s)) : "",
      r.extrapolated ? 1 : 0);
  const ProductionEstimate* e = r.production ? &*r.production : nullptr;
  const ProductionPoint* ch = e ? e->reference() : nullptr;
  const auto num = [](bool have, double v) { return have ? fmt::format("{}", v) : std::string(); };
  out += fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", iv(&Uncertainty::tau_star, false),
      iv(&Uncertainty::tau_star, true), iv(&Uncertainty::band_lo, false), iv(&Uncertainty::band_lo, true),
      iv(&Uncertainty::band_hi, false), iv(&Uncertainty::band_hi, true), num(ch, ch ? ch->fcd : 0.0),
      num(e, e ? e->conventional_point.fcd : 0.0), num(ch, ch ? ch->folds : 0.0),
      num(e, e ? e->conventional_point.folds : 0.0), num(e, e ? e->ratio : 0.0),
      r.production ? (r.production->conventional.from_table ? "table" : "analytical fallback") : "",
      csv_cell(warnings));
  return out;
}

std::string design_csv(const DesignRun& run) {
  std::string out = design_csv_header(run.units);
  for (const DesignedWell& d : run.designed) out += design_csv_row(d, run.units);
  return out;
}

std::string conventional_reference_text(const DesignRun& run) {
  return run.table_has_conventional ? "the table's conventional reference (a uniform layer of the same "
                                      "proppant mass computed by the "
                                      "campaign; conventional_source: table)"
                                    : "none in this table: the analytical fallback, a uniform layer with the "
                                      "table's pillar porosity "
                                      "(conventional_source: analytical fallback; docs/design.md)";
}

std::string design_stages_csv_header() {
  return "id,cycle,tau,pulse,minutes,volume_m3,volume_bbl,proppant_kg,proppant_lb\n";
}

std::string design_stages_csv_rows(const DesignedWell& d) {
  std::string out;
  for (const PumpStage& s : pump_stages(d.result.cycles)) {
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", csv_cell(d.well->id), s.cycle, s.tau, s.pulse,
                       minutes(s.duration_s), s.volume_m3, s.volume_m3 / units::barrel, s.proppant_kg,
                       s.proppant_kg / units::pound);
  }
  return out;
}

std::string design_stages_csv(const DesignRun& run) {
  std::string out = design_stages_csv_header();
  for (const DesignedWell& d : run.designed) out += design_stages_csv_rows(d);
  return out;
}

}  // namespace chanfrac::design
