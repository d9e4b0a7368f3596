// Production estimate of a designed well (well_production.hpp).
#include "design/well_production.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/conductivity.hpp"
#include "model/mesh.hpp"
#include "model/require.hpp"
#include "text/number.hpp"

namespace chanfrac::design {

namespace {

std::string fmt_num(double v, int precision = 3) { return text::significant(v, precision); }

ProductionPoint point(const std::string& label, double tau, double K, double k, double xf,
                      const DrainageAssumptions& d) {
  ProductionPoint p;
  p.label = label;
  p.tau = tau;
  p.K_m3 = K;
  p.fcd = dimensionless_conductivity(K, k, xf);
  p.rw = effective_wellbore_radius(p.fcd, xf);
  p.folds = folds_of_increase(p.rw.radius, d);
  return p;
}

/// x_f given, or from the proppant volume (header); empty basis when neither is possible.
std::optional<double> half_length(const surrogate::Surrogate& s, const wells::Well& w, double tau,
                                  const OutUnits& u, std::string& basis) {
  if (w.half_length_m) {
    basis = "given";
    return w.half_length_m;
  }
  if (!w.proppant_volume_m3 || !w.pay_zone_m) return std::nullopt;
  const double w0 = w.initial_aperture_m.value_or(s.table().provenance.initial_pillar_height_m);
  const double a = tau / (1.0 + tau);
  basis = "estimated: x_f = V / (2 h w0 a) with V = " + u.volume_text(*w.proppant_volume_m3) +
          " of proppant as pillar volume, fracture height h = pay zone " + u.length_text(*w.pay_zone_m, 3) +
          ", w0 = " + u.small_text(w0) + " (" +
          (w.initial_aperture_m ? "the well's initial aperture" : "the table's pillar height h0") +
          "), a = tau/(1+tau) = " + fmt_num(a) + " at tau " + fmt_num(tau);
  return half_length_from_proppant(*w.proppant_volume_m3, *w.pay_zone_m, w0, a);
}

}  // namespace

ConventionalPack conventional_pack_analytical(double areal_mass_kg_m2, double porosity, double d_ave_m,
                                              double grain_density_kg_m3) {
  model::detail::require_positive("conventional areal proppant mass [kg/m2]", areal_mass_kg_m2);
  model::detail::require_positive("proppant d_ave [m]", d_ave_m);
  model::detail::require_positive("grain density [kg/m3]", grain_density_kg_m3);
  if (!(porosity > 0.0 && porosity < 1.0)) model::detail::reject("pack porosity", porosity, "(0, 1)");
  ConventionalPack c;
  c.areal_mass_kg_m2 = areal_mass_kg_m2;
  c.porosity = porosity;
  c.thickness_m = areal_mass_kg_m2 / (grain_density_kg_m3 * (1.0 - porosity));
  c.K_m3 = model::pillar_permeability(d_ave_m, porosity) * c.thickness_m;
  c.from_table = false;
  return c;
}

std::optional<ConventionalPack> conventional_pack_from_table(const surrogate::Surrogate& s,
                                                             const Conditions& c, double tau,
                                                             bool allow_extrapolation, std::string& why_not) {
  if (!s.has_conventional()) {
    why_not = "the table has no conventional reference";
    return std::nullopt;
  }
  const surrogate::Query q{.mesh = c.mesh,
                           .concentration_kg_m2 = c.concentration_kg_m2,
                           .modulus_Pa = c.modulus_Pa,
                           .lambda = std::nullopt,
                           .tau = tau,
                           .stress_Pa = c.stress_Pa};
  const surrogate::Table& t = s.table();
  const auto node_K = [&t](const surrogate::NodeRef& n) {
    if (n.closed) return 0.0;  // a crushed layer: K_conv = 0, as a closed channel node
    const surrogate::ConventionalGrid& g = *t.conventional;
    return model::conventional_conductivity(g.porosity[n.flat], g.thickness[n.flat],
                                            model::d_ave_m(g.axes.mesh[n.index[0]].label));
  };
  try {
    ConventionalPack p;
    p.areal_mass_kg_m2 = c.concentration_kg_m2 * tau / (1.0 + tau);
    p.from_table = true;
    const surrogate::Value phi =
        s.evaluate_conventional(surrogate::ConventionalField::porosity, q, allow_extrapolation);
    if (phi.closed_cell) {
      const surrogate::Value K = s.evaluate_conventional_nodes(q, node_K, allow_extrapolation);
      p.porosity = p.thickness_m = std::nan("");
      p.K_m3 = K.value;
      p.note = "a conventional layer node next to this point is crushed (K_conv = 0 there)";
    } else {
      const surrogate::Value w =
          s.evaluate_conventional(surrogate::ConventionalField::thickness, q, allow_extrapolation);
      p.porosity = phi.value;
      p.thickness_m = w.value;
      p.K_m3 = model::conventional_conductivity(p.porosity, p.thickness_m, analytic_d_ave_m(s, c.mesh));
      if (phi.extrapolated || w.extrapolated)
        p.note = "extrapolated: " + (phi.note.empty() ? w.note : phi.note);
    }
    return p;
  } catch (const surrogate::OutOfTable& e) {
    why_not = std::string("the table's conventional reference does not hold this point: ") + e.what();
    return std::nullopt;
  }
}

std::optional<ProductionEstimate> estimate_production(const surrogate::Surrogate& s, const wells::Well& w,
                                                      const Result& r, const Options& o,
                                                      const DrainageAssumptions& d, std::string& why_not) {
  if (!w.permeability_m2) {
    why_not = "no production estimate: the well does not give permeability_mD";
    return std::nullopt;
  }
  ProductionEstimate e;
  e.permeability_m2 = *w.permeability_m2;
  e.drainage = d;
  e.reference_tau = r.at_pumped ? r.at_pumped->tau : r.tau_recommended;
  const auto xf = half_length(s, w, e.reference_tau, o.units, e.half_length_basis);
  if (!xf) {
    why_not =
        "no production estimate: the well gives neither half_length_m nor proppant_volume_m3 and pay_zone_m";
    return std::nullopt;
  }
  e.half_length_m = *xf;
  const double k = e.permeability_m2;
  const double ref_K = r.at_pumped ? r.at_pumped->k.K : r.at_recommended.k.K;
  const double c = r.conditions.concentration_kg_m2;
  try {
    if (r.at_pumped)
      e.channel.push_back(point("pumped", r.at_pumped->tau, r.at_pumped->k.K, k, e.half_length_m, d));
    e.channel.push_back(point("recommended", r.tau_recommended, r.at_recommended.k.K, k, e.half_length_m, d));
    e.channel.push_back(point("tau*", r.tau_star, r.K_star_m3, k, e.half_length_m, d));
    std::string why;
    if (auto from_table =
            conventional_pack_from_table(s, r.conditions, e.reference_tau, o.allow_extrapolation, why)) {
      e.conventional = *from_table;
    } else {
      const CurvePoint at_ref = evaluate_at(s, r.conditions, e.reference_tau, o);
      const double d_ave = analytic_d_ave_m(s, r.conditions.mesh);
      e.conventional =
          conventional_pack_analytical(c * e.reference_tau / (1.0 + e.reference_tau), at_ref.porosity, d_ave);
      e.conventional.note = why;
    }
    e.conventional_point = point("conventional", e.reference_tau, e.conventional.K_m3, k, e.half_length_m, d);
    e.ratio =
        point("reference", e.reference_tau, ref_K, k, e.half_length_m, d).folds / e.conventional_point.folds;
  } catch (const std::invalid_argument& ex) {
    why_not = std::string("no production estimate: ") + ex.what();
    return std::nullopt;
  }
  return e;
}

}  // namespace chanfrac::design
