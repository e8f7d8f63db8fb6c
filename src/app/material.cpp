// `crater material`: drive one material point (no mesh) along a strain path, or sweep a strength
// model's flow stress against strain rate, temperature or pressure, the way the paper's figures
// 3 and 1 show a model. The material comes from a deck's [materials] table (other sections are
// ignored, so a run deck works too) or, without a deck, from --model with the struct defaults.
//
//   crater material --deck examples/materials/steel_jc.toml --material steel
//       --path pure_shear --rate 1e5 --temperature 293 --strain 1.0 -o out/steel
//   crater material --deck ... --material steel --sweep rate --plastic-strains 0,0.1,0.5 -o ...
//   crater material examples/materials/edm3.toml --material edm3 --path oedometric
//       --density 2100 --unload -o out/edm3          (POREQST, a [porosity] table)
//
// Writes OUTDIR/material.csv (path; POREQST paths also OUTDIR/surfaces.csv) or
// OUTDIR/sweep_<kind>.csv, its plot (.png, matplotlib via tools/plot_material_csv.py; --no-plot
// skips it) and OUTDIR/material.toml (the resolved [materials.NAME] table).
// Docs: docs/materials.md.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.hpp"
#include "app/material_plot.hpp"
#include "io/atomic_file.hpp"
#include "materials/porosity/porous_path.hpp"
#include "materials/strength/material_point.hpp"
#include "setup/deck.hpp"
#include "setup/deck_sections.hpp"

namespace crater::app {

namespace {

struct MaterialArgs {
  std::string deck, material, model = "johnson_cook", outdir = "out/material";
  std::vector<std::string> sets;
  std::string path = "pure_shear", sweep;
  double rate = 1e5, temperature = 293.0, strain = 1.0;
  int steps = 1000;
  bool adiabatic = false;
  double pressure = std::nan("");  // NaN: not given
  double energy = std::nan("");
  double density = std::nan("");  // porous paths: the density the confined loading reaches
  bool unload = false;
  bool no_plot = false;
  std::vector<double> plastic_strains{0.0, 0.1, 0.5};
  double from = std::nan(""), to = std::nan("");
  int points = 81;
};

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The named material of a deck (or of a one-material deck built from --model), with --set.
Material load_material(const MaterialArgs& a, toml::table& resolved) {
  std::string text, file = a.deck, name = a.material;
  if (!a.deck.empty()) {
    std::ifstream in(a.deck, std::ios::binary);
    if (!in) throw BadInput(fmt::format("{}: error: cannot read the deck file", a.deck));
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  } else {
    file = "(--model)";
    if (name.empty()) name = "material";
    text = fmt::format(
        "[materials.{}]\neos = \"mie_gruneisen\"\n[materials.{}.strength]\n"
        "model = \"{}\"\n",
        name, name, a.model);
  }
  toml::table deck;
  try {
    deck = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw BadInput(fmt::format("{}:{}:{}: error: TOML syntax: {}", file, e.source().begin.line,
                               e.source().begin.column, e.description()));
  }
  std::vector<std::string> errors;
  for (const auto& s : a.sets) apply_override(deck, s, errors);
  setup::Diagnostics diag(file);
  Problem p;
  setup::TableReader root(&deck, &p.resolved, "", diag);
  setup::read_materials(root.table("materials"), p,
                        std::filesystem::path(a.deck.empty() ? "." : a.deck).parent_path());
  for (const auto& m : diag.messages()) errors.push_back(m);
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors) {
      if (!all.empty()) all += '\n';
      all += e;
    }
    throw BadInput(all);
  }
  std::string names;
  for (std::size_t k = 1; k < p.materials.size(); ++k) {
    if (k > 1) names += ", ";
    names += p.materials[k].name;
    if (p.materials[k].name == name || (name.empty() && p.materials.size() == 2)) {
      if (!p.materials[k].strength)
        throw BadInput(fmt::format("{}: error: materials.{} has no [materials.{}.strength] table",
                                   file, p.materials[k].name, p.materials[k].name));
      if (const auto* t = p.resolved["materials"][p.materials[k].name].as_table())
        resolved.insert_or_assign(p.materials[k].name, *t);
      return p.materials[k];
    }
  }
  throw BadInput(name.empty()
                     ? fmt::format("{}: error: the deck defines several materials ({}); "
                                   "choose one with --material",
                                   file, names)
                     : fmt::format("{}: error: --material {}: not in the deck; defined: {}", file,
                                   name, names));
}

std::string g(double x) {
  return fmt::format("{:.10g}", x);
}

void write_path(const MaterialArgs& a, const Material& m, const std::filesystem::path& dir) {
  strength::PathOptions o;
  o.path = a.path == "uniaxial_strain" ? strength::StrainPath::uniaxial_strain
                                       : strength::StrainPath::pure_shear;
  o.rate = a.rate;
  o.strain = a.strain;
  o.steps = a.steps;
  o.T0 = a.temperature;
  o.adiabatic = a.adiabatic;
  if (!std::isnan(a.pressure)) o.pressure = a.pressure;
  std::vector<strength::PathPoint> pts;
  try {
    pts = strength::integrate_path(*m.strength, m.eos, o);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("crater material: ") + e.what());
  }
  std::string csv =
      "time,strain,exx,exy,eps_p,sxx,syy,szz,sxy,von_mises,yield,shear_modulus,pressure,"
      "temperature,T_strength,density,sie,plastic_work\n";
  for (const auto& q : pts)
    csv +=
        fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", g(q.time),
                    g(q.strain), g(q.exx), g(q.exy), g(q.eps_p), g(q.s.xx), g(q.s.yy), g(q.s.zz()),
                    g(q.s.xy), g(q.von_mises), g(q.yield), g(q.shear_modulus), g(q.P), g(q.T),
                    g(a.adiabatic ? q.T : a.temperature), g(q.rho), g(q.sie), g(q.plastic_work));
  io::write_file_atomic(dir / "material.csv", csv);
  const auto& end = pts.back();
  std::cout << fmt::format(
      "crater material: {} {} to equivalent strain {:g} at {:g} /s, {} steps: eps_p = {:.4g}, "
      "von Mises = {:.4g} Pa, Y = {:.4g} Pa, P = {:.4g} Pa, T = {:.4g} K -> {}\n",
      m.name, a.path, a.strain, a.rate, a.steps, end.eps_p, end.von_mises, end.yield, end.P, end.T,
      (dir / "material.csv").string());
}

// POREQST's surfaces in the (rho, P) plane at the path's initial energy, no deviator (the paper's
// figure 5): the virgin elastic line and intermediate surfaces P_i (eq. 2.5) where they lie
// between the re-opening curve and the compaction surface, below which the dense EOS takes over
// (NaN elsewhere), Sigma_c f (eq. 2.7), sigma_o (eq. 2.8) and the dense P_s (eq. 2.2).
void write_surfaces(const Material& mat, const std::vector<porosity::PorousPoint>& pts, double sie,
                    const std::filesystem::path& file) {
  const auto& m = *mat.porosity;
  std::vector<double> rho_i;
  for (int k = 0; k <= 4; ++k) rho_i.push_back(m.rho0 + 0.25 * k * (m.rho_s - m.rho0));
  double lo = m.rho0, hi = m.rho_s;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    lo = std::min(lo, pts[k].rho);
    hi = std::max(hi, pts[k].rho);
    // The intermediate surface each leg ends on.
    const bool leg_end = k + 1 == pts.size() || pts[k + 1].leg != pts[k].leg;
    if (leg_end && std::none_of(rho_i.begin(), rho_i.end(),
                                [&](double r) { return std::abs(r - pts[k].rho_i) < 0.01; }))
      rho_i.push_back(pts[k].rho_i);
  }
  lo *= 0.95;
  hi *= 1.1;
  std::string csv = "rho,compaction_stress,reopening,dense";
  for (std::size_t k = 0; k < rho_i.size(); ++k)
    csv += k == 0 ? std::string(",elastic") : fmt::format(",intermediate_{:.6g}", rho_i[k]);
  csv += '\n';
  const double f = m.softening(sie);
  const int n = 400;
  for (int j = 0; j <= n; ++j) {
    const double rho = lo + (hi - lo) * j / n;
    const double sigma_c = m.compaction_stress(rho) * f;
    const double sigma_o = -m.P_l * (rho / m.rho_1) * f;
    const double ps = eos::evaluate(mat.eos, rho, sie).p;
    csv += fmt::format("{},{},{},{}", g(rho), g(sigma_c), g(sigma_o), g(ps));
    for (double ri : rho_i) {
      const double pi = porosity::intermediate_pressure(m, rho, sie, ri);
      const bool on = pi >= sigma_o && pi <= sigma_c && pi >= ps;
      csv += ',';
      csv += on ? g(pi) : std::string("nan");
    }
    csv += '\n';
  }
  io::write_file_atomic(file, csv);
}

// A porous material's uniaxial-strain paths (materials/porosity/porous_path.hpp).
void write_porous_path(const MaterialArgs& a, const Material& m, const std::filesystem::path& dir) {
  porosity::PorousPathOptions o;
  o.path = a.path == "tension" ? porosity::PorousPath::tension : porosity::PorousPath::oedometric;
  if (std::isnan(a.density)) {
    if (o.path == porosity::PorousPath::oedometric)
      throw BadInput(
          "crater material: --path oedometric needs --density RHO (kg/m^3, the "
          "density the confined loading reaches)");
  } else {
    o.density = a.density;
  }
  o.unload = a.unload;
  o.steps = a.steps;
  o.rate = a.rate;
  o.sie0 = std::isnan(a.energy) ? 0.0 : a.energy;
  std::vector<porosity::PorousPoint> pts;
  try {
    pts = porosity::integrate_porous_path(*m.porosity, m.eos, *m.strength, o);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("crater material: --path ") + a.path + ": " + e.what());
  }
  std::string csv =
      "time,leg,exx,rho,rho_i,sie,P,axial_stress,S_xx,S_yy,S_zz,S_min,S_max,first_principal,"
      "von_mises,yield,shear_modulus,eps_p,branch,damage,sigma_c,sigma_o\n";
  for (const auto& q : pts)
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                       g(q.time), static_cast<int>(q.leg), g(q.exx), g(q.rho), g(q.rho_i), g(q.sie),
                       g(q.P), g(q.axial), g(q.s.xx), g(q.s.yy), g(q.s.zz()), g(q.s_min),
                       g(q.s_max), g(q.first_principal), g(q.von_mises), g(q.yield),
                       g(q.shear_modulus), g(q.eps_p), static_cast<int>(q.branch), g(q.damage),
                       g(q.sigma_c), g(q.sigma_o));
  io::write_file_atomic(dir / "material.csv", csv);
  write_surfaces(m, pts, o.sie0, dir / "surfaces.csv");
  const auto& end = pts.back();
  static const char* kBranch[] = {"elastic", "re-opening", "compaction", "dense", "failed"};
  std::cout << fmt::format(
      "crater material: {} {}{}{}, {} points: end rho = {:.6g} kg/m^3, rho_i = {:.6g} kg/m^3, "
      "P = {:.4g} Pa, axial stress = {:.4g} Pa, first principal = {:.4g} Pa, branch {} -> {}\n",
      m.name, a.path, o.density > 0.0 ? fmt::format(" via {:g} kg/m^3", o.density) : "",
      o.path == porosity::PorousPath::oedometric && o.unload ? " and unloading" : "", pts.size(),
      end.rho, end.rho_i, end.P, end.axial, end.first_principal,
      kBranch[static_cast<int>(end.branch)], (dir / "material.csv").string());
}

// Flow stress Y(x) at each plastic strain, x = rate, temperature or pressure.
void write_sweep(const MaterialArgs& a, const Material& m, const std::filesystem::path& dir) {
  const auto& model = *m.strength;
  const auto* jc = std::get_if<strength::JohnsonCook>(&model);
  const auto* pd = std::get_if<strength::PressureDependent>(&model);
  double lo = 0, hi = 0;
  bool log_axis = false;
  if (a.sweep == "rate") {
    lo = 1e-3, hi = 1e7, log_axis = true;
  } else if (a.sweep == "temperature") {
    lo = jc ? jc->T_room : 0.0;
    hi = jc ? jc->T_room + 1.1 * (jc->T_melt - jc->T_room) : 2000.0;
  } else {
    lo = pd && !pd->yield_of_p.x.empty() ? std::min(0.0, pd->yield_of_p.x.front()) : 0.0;
    hi = pd && !pd->yield_of_p.x.empty() ? 1.2 * pd->yield_of_p.x.back() : 10e9;
  }
  if (!std::isnan(a.from)) lo = a.from;
  if (!std::isnan(a.to)) hi = a.to;
  if (!(hi > lo) || (log_axis && !(lo > 0.0)))
    throw BadInput(fmt::format("crater material: --sweep {}: need from < to{} (got {:g}, {:g})",
                               a.sweep, log_axis ? " and from > 0" : "", lo, hi));
  const double rho0 = eos::reference_density(m.eos);
  std::string csv = a.sweep;
  for (double e : a.plastic_strains) csv += fmt::format(",yield_eps_p_{:g}", e);
  csv += '\n';
  for (int k = 0; k < a.points; ++k) {
    const double t = a.points == 1 ? 0.0 : static_cast<double>(k) / (a.points - 1);
    const double x = log_axis ? lo * std::pow(hi / lo, t) : lo + t * (hi - lo);
    strength::StrengthState st;
    st.eps_rate = a.rate;
    st.T = a.temperature;
    st.p = std::isnan(a.pressure) ? 0.0 : a.pressure;
    if (a.sweep == "rate") st.eps_rate = x;
    if (a.sweep == "temperature") st.T = x;
    if (a.sweep == "pressure") st.p = x;
    st.sie = std::isnan(a.energy) ? eos::energy_from_temperature(m.eos, rho0, st.T) : a.energy;
    csv += g(x);
    for (double e : a.plastic_strains) {
      st.eps_p = e;
      csv += ',';
      csv += g(strength::yield_stress(model, st));
    }
    csv += '\n';
  }
  const auto file = dir / ("sweep_" + a.sweep + ".csv");
  io::write_file_atomic(file, csv);
  std::cout << fmt::format(
      "crater material: {} flow stress against {} ({:g} .. {:g}, {} points) "
      "-> {}\n",
      m.name, a.sweep, lo, hi, a.points, file.string());
}

}  // namespace

void add_material_command(CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<MaterialArgs>();
  CLI::App* cmd = app.add_subcommand(
      "material",
      "Drive one material point along a strain path (no mesh), or sweep a strength model's flow "
      "stress against strain rate, temperature or pressure");
  cmd->add_option("DECK,--deck", a->deck,
                  "Deck with a [materials] table (other sections are ignored)");
  cmd->add_option("--material", a->material,
                  "Material name in the deck (optional when it defines only one)");
  cmd->add_option("--model", a->model,
                  "Without a deck: this strength model with its default (reconstructed steel) "
                  "parameters and a default Mie-Grueneisen steel EOS; change them with --set "
                  "materials.material.strength.KEY=VALUE")
      ->check(CLI::IsMember({"elastic_plastic", "johnson_cook", "pressure_dependent"}));
  add_set_option(*cmd, a->sets);
  cmd->add_option("-o,--outdir", a->outdir, "Output directory")->capture_default_str();
  CLI::Option* path_opt =
      cmd->add_option("--path", a->path,
                      "Strain path: pure_shear (d eps_xy only, no volume change) or "
                      "uniaxial_strain (compression along x, the EOS gives the pressure); for a "
                      "material with a [porosity] table (POREQST): oedometric (confined "
                      "compression to --density, default for such materials) or tension "
                      "(extension until pore re-opening or failure, after loading to --density "
                      "and unloading when --density is given)")
          ->check(CLI::IsMember({"pure_shear", "uniaxial_strain", "oedometric", "tension"}))
          ->capture_default_str();
  cmd->add_option("--density", a->density,
                  "POREQST paths: the density the confined loading reaches, kg/m^3 (> rho0)");
  cmd->add_flag("--unload", a->unload,
                "POREQST oedometric path: unload to zero axial stress after the loading");
  cmd->add_option("--rate", a->rate,
                  "Equivalent strain rate sqrt(2/3 de:de)/dt, 1/s (also the rate of the "
                  "temperature/pressure sweeps)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--temperature", a->temperature, "Initial (or sweep) temperature, K")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--strain", a->strain, "Final equivalent total strain of the path")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--steps", a->steps, "Equal strain increments along the path")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_flag("--adiabatic", a->adiabatic,
                "Let the temperature the strength model sees follow the EOS energy (plastic "
                "and PdV work); default: isothermal at --temperature");
  cmd->add_option("--pressure", a->pressure,
                  "Pressure the strength model sees, Pa (path: instead of the EOS pressure; "
                  "sweeps: default 0)");
  cmd->add_option("--energy", a->energy,
                  "Specific internal energy for the softening f(e) in sweeps, J/kg (default: the "
                  "EOS energy at --temperature)");
  cmd->add_option("--sweep", a->sweep,
                  "Instead of a path: flow stress against rate (log), temperature or pressure")
      ->check(CLI::IsMember({"rate", "temperature", "pressure"}));
  cmd->add_option("--plastic-strains", a->plastic_strains,
                  "Plastic strains of the sweep curves (comma separated)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--from", a->from, "Sweep start (default: 1e-3 /s, T_room, min(0, P_1))");
  cmd->add_option("--to", a->to,
                  "Sweep end (default: 1e7 /s, 1.1 (T_melt - T_room) above "
                  "T_room, 1.2 P_N)");
  cmd->add_option("--points", a->points, "Sweep points")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_flag("--no-plot", a->no_plot, "Write the CSV only, without its PNG plot");
  cmd->callback([a, path_opt, &ctx] {
    try {
      toml::table resolved;
      const Material m = load_material(*a, resolved);
      const bool porous_path = a->path == "oedometric" || a->path == "tension";
      if (m.porosity && a->sweep.empty()) {
        if (path_opt->count() == 0) a->path = "oedometric";
        if (!(a->path == "oedometric" || a->path == "tension"))
          throw BadInput(fmt::format(
              "crater material: --path {}: materials.{} is porous ([materials.{}.porosity]); "
              "its paths are oedometric and tension",
              a->path, m.name, m.name));
      } else if (porous_path && a->sweep.empty()) {
        throw BadInput(fmt::format(
            "crater material: --path {} needs a porous material (a [materials.{}.porosity] "
            "table)",
            a->path, m.name));
      }
      const std::filesystem::path dir(a->outdir);
      std::filesystem::create_directories(dir);
      std::ostringstream os;
      os << toml::table{{"materials", resolved}} << '\n';
      io::write_file_atomic(dir / "material.toml", os.str());
      if (a->sweep.empty() && m.porosity)
        write_porous_path(*a, m, dir);
      else if (a->sweep.empty())
        write_path(*a, m, dir);
      else
        write_sweep(*a, m, dir);
      if (!a->no_plot) {
        const auto csv = dir / (a->sweep.empty() ? std::string("material.csv")
                                                 : fmt::format("sweep_{}.csv", a->sweep));
        std::string why;
        if (plot_material_csv(csv, why))
          std::cout << "crater material: plot -> "
                    << csv.parent_path() / (csv.stem().string() + ".png") << '\n';
        else  // the CSV is the result; a missing plot is worth a warning, not a failure
          std::cerr << "crater material: warning: no plot: " << why << '\n';
      }
      ctx.exit_code = kExitOk;
    } catch (const BadInput& e) {
      std::cerr << e.what() << '\n';
      ctx.exit_code = kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "crater material: error: " << e.what() << '\n';
      ctx.exit_code = kExitRunFailed;
    }
  });
}

}  // namespace crater::app
