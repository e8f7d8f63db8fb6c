// The [materials.NAME] sections: an EOS name and that EOS struct's parameters by field name,
// and the optional [materials.NAME.strength], [materials.NAME.damage] and
// [materials.NAME.porosity] sub-tables.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "setup/deck_sections.hpp"

namespace crater::setup {

namespace {

template <typename T>
struct Field {
  const char* name;
  double T::*member;
  Range range;
};

// Reads every parameter of one EOS struct, defaulting to the struct's own defaults.
template <typename T>
T read_fields(TableReader& r, std::initializer_list<Field<T>> fields) {
  T m{};
  for (const auto& f : fields) m.*(f.member) = r.number(f.name, m.*(f.member), f.range);
  return m;
}

const std::vector<std::string> kEosNames = {
    "ideal_gas", "stiffened_gas", "mie_gruneisen", "linear_mie_gruneisen", "tillotson", "sesame"};

bool valid_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::optional<eos::Eos> read_eos(TableReader& r, const std::string& eos_name,
                                 const std::filesystem::path& deck_dir) {
  const Range pos = Range::positive(), nonneg = Range::non_negative(), any = Range::any();
  const Range gas_gamma = Range::above(1.0);
  using namespace eos;
  if (eos_name == "ideal_gas")
    return read_fields<IdealGas>(r, {{"gamma", &IdealGas::gamma, gas_gamma},
                                     {"cv", &IdealGas::cv, pos},
                                     {"rho_ref", &IdealGas::rho_ref, pos}});
  if (eos_name == "stiffened_gas")
    return read_fields<StiffenedGas>(r, {{"gamma", &StiffenedGas::gamma, gas_gamma},
                                         {"p_inf", &StiffenedGas::p_inf, nonneg},
                                         {"cv", &StiffenedGas::cv, pos},
                                         {"rho_ref", &StiffenedGas::rho_ref, pos}});
  if (eos_name == "mie_gruneisen")
    return read_fields<MieGruneisen>(r, {{"rho0", &MieGruneisen::rho0, pos},
                                         {"c0", &MieGruneisen::c0, pos},
                                         {"s", &MieGruneisen::s, nonneg},
                                         {"gamma0", &MieGruneisen::gamma0, nonneg},
                                         {"cv", &MieGruneisen::cv, pos},
                                         {"T0", &MieGruneisen::T0, nonneg}});
  if (eos_name == "linear_mie_gruneisen")
    return read_fields<LinearMieGruneisen>(r, {{"rho_s", &LinearMieGruneisen::rho_s, pos},
                                               {"K_s", &LinearMieGruneisen::K_s, pos},
                                               {"gamma", &LinearMieGruneisen::gamma, nonneg},
                                               {"cv", &LinearMieGruneisen::cv, pos},
                                               {"T0", &LinearMieGruneisen::T0, nonneg}});
  if (eos_name == "tillotson") {
    auto t = read_fields<Tillotson>(r, {{"rho0", &Tillotson::rho0, pos},
                                        {"A", &Tillotson::A, pos},  // c^2(rho0, 0) = A / rho0
                                        {"B", &Tillotson::B, any},
                                        {"a", &Tillotson::a, nonneg},
                                        {"b", &Tillotson::b, nonneg},
                                        {"alpha", &Tillotson::alpha, nonneg},
                                        {"beta", &Tillotson::beta, nonneg},
                                        {"E0", &Tillotson::E0, pos},
                                        {"E_iv", &Tillotson::E_iv, nonneg},
                                        {"E_cv", &Tillotson::E_cv, pos},
                                        {"cv", &Tillotson::cv, pos},
                                        {"T0", &Tillotson::T0, nonneg}});
    if (!(t.E_cv > t.E_iv))
      r.fail("E_cv",
             fmt::format("{}: E_cv = {:g} must exceed E_iv = {:g}", r.path(), t.E_cv, t.E_iv));
    return t;
  }
  if (eos_name == "sesame") {
    if (!r.has("file")) r.fail("file", r.key_path("file") + ": required key is missing (a path)");
    if (!r.has("material_id"))
      r.fail("material_id",
             r.key_path("material_id") + ": required key is missing (an integer >= 1)");
    const auto file = r.optional_string("file");
    const auto id = r.optional_integer("material_id", 1, 999999);
    if (!file || !id) return std::nullopt;
    std::filesystem::path path(*file);
    if (path.is_relative()) path = deck_dir / path;
    try {
      return read_sesame(path.string(), static_cast<int>(*id));
    } catch (const std::exception& e) {
      r.fail("file", fmt::format("{} = \"{}\": {}", r.key_path("file"), *file, e.what()));
      return std::nullopt;
    }
  }
  return std::nullopt;
}

// Every EOS must give a finite pressure and a positive, finite sound speed at its reference state
// (reference density, 293 K): parameters each in range can still combine to c^2 <= 0 or
// overflow, and the first time step would then be meaningless.
void check_reference_state(TableReader& r, const eos::Eos& e) {
  constexpr double kTref = 293.0;
  const double rho = eos::reference_density(e);
  const double sie = eos::energy_from_temperature(e, rho, kTref);
  const eos::Point pt = eos::evaluate(e, rho, sie);
  if (std::isfinite(pt.p) && std::isfinite(pt.c2) && pt.c2 > 0.0) return;
  r.fail("eos", fmt::format("{}: the {} parameters give p = {:g} Pa and c^2 = {:g} m^2/s^2 at the "
                            "reference state (rho = {:g} kg/m^3, T = {:g} K, e = {:g} J/kg); "
                            "c^2 must be positive and finite there",
                            r.path(), eos::name(e), pt.p, pt.c2, rho, kTref, sie));
}

const std::vector<std::string> kStrengthNames = {"elastic_plastic", "johnson_cook",
                                                 "pressure_dependent"};

// An array of numbers, each in `r`; echoed as given. nullopt (error recorded) otherwise.
std::optional<std::vector<double>> read_array(TableReader& r, std::string_view key, Range range) {
  const toml::node* n = r.node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  bool numbers = a != nullptr;
  if (a)
    for (const auto& v : *a) numbers = numbers && v.is_number();
  if (!numbers) {
    r.fail(key, fmt::format("{} = {}: expected an array of numbers, got {}", r.key_path(key),
                            render(*n), a ? "an array with a non-number" : type_name(*n)));
    return std::nullopt;
  }
  std::vector<double> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const double x = (*a)[k].value<double>().value_or(0.0);
    if (!range.contains(x)) {
      r.fail(key, fmt::format("{} = {}: entry {} = {:g} out of range, each entry allowed in {}",
                              r.key_path(key), render(*n), k, x, range.describe()));
      return std::nullopt;
    }
    out.push_back(x);
  }
  toml::array echo;
  for (double x : out) echo.push_back(x);
  r.echo(key, std::move(echo));
  return out;
}

// A required table: abscissae `xkey` strictly increasing, values `ykey` of equal length.
std::optional<strength::PiecewiseLinear> read_table(TableReader& r, std::string_view xkey,
                                                    std::string_view ykey, Range yrange) {
  for (auto key : {xkey, ykey})
    if (!r.has(key))
      r.fail(key,
             fmt::format("{}: required key is missing (an array of numbers)", r.key_path(key)));
  auto x = read_array(r, xkey, Range::any());
  auto y = read_array(r, ykey, yrange);
  if (!x || !y) return std::nullopt;
  bool ok = true;
  if (x->empty()) {
    r.fail(xkey, fmt::format("{} = []: needs at least 1 point", r.key_path(xkey)));
    ok = false;
  }
  for (std::size_t k = 1; k < x->size(); ++k)
    if (!((*x)[k] > (*x)[k - 1])) {
      r.fail(xkey, fmt::format("{} = {}: must be strictly increasing, but entry {} = {:g} <= "
                               "entry {} = {:g}",
                               r.key_path(xkey), render(*r.input()->get(xkey)), k, (*x)[k], k - 1,
                               (*x)[k - 1]));
      ok = false;
      break;
    }
  if (x->size() != y->size()) {
    r.fail(ykey,
           fmt::format("{} = {}: {} values but {} has {} (lengths must be equal)", r.key_path(ykey),
                       render(*r.input()->get(ykey)), y->size(), r.key_path(xkey), x->size()));
    ok = false;
  }
  if (!ok) return std::nullopt;
  return strength::PiecewiseLinear{std::move(*x), std::move(*y)};
}

// [materials.NAME.strength]: `model` and that model's parameters (defaults from its struct).
std::optional<strength::Model> read_strength(TableReader r) {
  if (!r.input()) return std::nullopt;
  if (!r.has("model"))
    r.fail("model", r.key_path("model") +
                        ": required key is missing (one of elastic_plastic, johnson_cook, "
                        "pressure_dependent)");
  const auto name = r.optional_string("model", kStrengthNames);
  if (!name) return std::nullopt;  // an unknown model makes every parameter look unknown
  const Range pos = Range::positive(), nonneg = Range::non_negative();
  std::optional<strength::Model> model;
  using namespace strength;
  if (*name == "elastic_plastic") {
    model = read_fields<ElasticPlastic>(r, {{"shear_modulus", &ElasticPlastic::G, pos},
                                            {"yield", &ElasticPlastic::Y0, nonneg},
                                            {"hardening", &ElasticPlastic::H, nonneg}});
  } else if (*name == "johnson_cook") {
    const auto jc = read_fields<JohnsonCook>(r, {{"shear_modulus", &JohnsonCook::G, pos},
                                                 {"A", &JohnsonCook::A, nonneg},
                                                 {"B", &JohnsonCook::B, nonneg},
                                                 {"n", &JohnsonCook::n, nonneg},
                                                 {"C", &JohnsonCook::C, nonneg},
                                                 {"m", &JohnsonCook::m, pos},
                                                 {"T_melt", &JohnsonCook::T_melt, pos},
                                                 {"T_room", &JohnsonCook::T_room, nonneg},
                                                 {"eps_dot0", &JohnsonCook::eps_dot0, pos}});
    if (!(jc.T_melt > jc.T_room))
      r.fail("T_melt", fmt::format("{} = {:g}: must exceed {} = {:g}", r.key_path("T_melt"),
                                   jc.T_melt, r.key_path("T_room"), jc.T_room));
    model = jc;
  } else {
    PressureDependent pd;
    auto y = read_table(r, "pressure", "yield_table", nonneg);
    auto g = read_table(r, "shear_pressure", "shear_table", pos);
    pd.e_melt = r.number("melt_energy", pd.e_melt, pos);
    if (y && g) {
      pd.yield_of_p = std::move(*y);
      pd.shear_of_p = std::move(*g);
      model = std::move(pd);
    }
  }
  r.finish();
  return model;
}

// [materials.NAME.damage]: the first-principal-stress (spall) criterion. Absent: none (+inf).
double read_damage(TableReader r) {
  double spall = std::numeric_limits<double>::infinity();
  if (!r.input()) return spall;
  if (auto s = r.optional_number("spall_strength", Range::positive())) spall = *s;
  r.finish();
  return spall;
}

// [materials.NAME.porosity]: POREQST (materials/porosity/poreqst.hpp). The dense reference
// constants default to the dense EOS's where it is eq. (2.2) or Mie-Grueneisen; the softening
// energy to the strength model's melt_energy.
std::optional<porosity::Poreqst> read_porosity(TableReader r, const Material& mat) {
  if (!r.input()) return std::nullopt;
  if (!r.has("model"))
    r.fail("model", r.key_path("model") + ": required key is missing (\"poreqst\")");
  const auto name = r.optional_string("model", {"poreqst"});
  if (!name) return std::nullopt;
  const Range pos = Range::positive(), nonneg = Range::non_negative();
  porosity::Poreqst pm;
  if (const auto* lmg = std::get_if<eos::LinearMieGruneisen>(&mat.eos)) {
    pm.rho_s = lmg->rho_s;
    pm.K_s = lmg->K_s;
    pm.gamma = lmg->gamma;
  } else if (const auto* mg = std::get_if<eos::MieGruneisen>(&mat.eos)) {
    pm.rho_s = mg->rho0;
    pm.K_s = mg->rho0 * mg->c0 * mg->c0;
    pm.gamma = mg->gamma0;
  } else {
    for (const char* k : {"rho_s", "K_s", "gamma"})
      if (!r.has(k))
        r.fail(k, r.key_path(k) +
                      ": required key is missing (the dense EOS is not eq. 2.2 or Mie-Grueneisen, "
                      "so its reference constants must be given)");
  }
  if (const auto* pd =
          mat.strength ? std::get_if<strength::PressureDependent>(&*mat.strength) : nullptr)
    pm.e_melt = pd->e_melt;
  pm.rho0 = r.number("rho0", pm.rho0, pos);
  pm.K0 = r.number("K0", pm.K0, pos);
  pm.G0 = r.number("G0", pm.G0, pos);
  pm.Y0 = r.number("Y0", pm.Y0, pos);
  pm.rho_s = r.number("rho_s", pm.rho_s, pos);
  pm.K_s = r.number("K_s", pm.K_s, pos);
  pm.gamma = r.number("gamma", pm.gamma, nonneg);
  pm.P_l = r.number("P_l", pm.P_l, nonneg);
  pm.eps_g = r.number("eps_g", pm.eps_g, pos);
  pm.e_melt = r.number("melt_energy", pm.e_melt, pos);
  pm.tensile_failure = r.boolean("tensile_failure", pm.tensile_failure);
  auto table = read_table(r, "compaction_density", "compaction_stress", nonneg);
  // The parent's strength key, for the message: "materials.NAME.strength".
  const std::string strength_key = r.path().substr(0, r.path().rfind('.')) + ".strength";
  if (!mat.strength)
    r.fail("model", strength_key + ": required table is missing: a porous material (" + r.path() +
                        ") needs the dense yield and shear modulus of eq. 2.6");
  // The constraints that make eqs. (2.5)-(2.6) meaningful, named by key (prepare() checks
  // them again for callers that build the model in code).
  bool ok = true;
  if (!(pm.rho0 < pm.rho_s)) {
    r.fail("rho0", fmt::format("{} = {:g}: must be below rho_s = {:g} (the dense density; "
                               "alpha0 = rho_s / rho0 must exceed 1)",
                               r.key_path("rho0"), pm.rho0, pm.rho_s));
    ok = false;
  } else if (!(pm.K_s / pm.K0 > pm.rho_s / pm.rho0)) {
    r.fail("K0", fmt::format("{} = {:g}: K_s / K0 = {:g} must exceed alpha0 = rho_s / rho0 = "
                             "{:g}, i.e. K0 < {:g} (L1 of eq. 2.5 must be positive)",
                             r.key_path("K0"), pm.K0, pm.K_s / pm.K0, pm.rho_s / pm.rho0,
                             pm.K_s * pm.rho0 / pm.rho_s));
    ok = false;
  }
  r.finish();
  if (!table || !mat.strength || !ok) return std::nullopt;
  pm.compaction = std::move(*table);
  if (pm.compaction.x.size() < 2) {
    r.fail("compaction_density",
           r.key_path("compaction_density") + ": needs at least 2 points (a slope to extrapolate)");
    return std::nullopt;
  }
  try {
    pm.prepare(mat.eos);
  } catch (const std::exception& e) {
    // What is left for prepare() to find: no rho_1 with P_s(rho_1, 0) = -P_l.
    r.fail("P_l", fmt::format("{} = {:g}: {}", r.key_path("P_l"), pm.P_l, e.what()));
    return std::nullopt;
  }
  return pm;
}

// `tags`: a table of parameter name -> "paper" | "literature" | "reconstructed".
void read_tags(TableReader& r, Material& mat) {
  const toml::node* n = r.node("tags");
  if (!n) return;
  const toml::table* t = n->as_table();
  if (!t) {
    r.fail("tags", fmt::format("{} = {}: expected a table of parameter = tag strings",
                               r.key_path("tags"), render(*n)));
    return;
  }
  toml::table echo;
  for (const auto& [key, value] : *t) {
    const auto tag = value.value<std::string>();
    if (!tag || (*tag != "paper" && *tag != "literature" && *tag != "reconstructed")) {
      r.fail("tags", fmt::format("{}.{} = {}: allowed \"paper\", \"literature\", "
                                 "\"reconstructed\"",
                                 r.key_path("tags"), key.str(), render(value)));
      continue;
    }
    mat.tags.emplace_back(std::string(key.str()), *tag);
    echo.insert(key, *tag);
  }
  r.echo("tags", std::move(echo));
}

}  // namespace

void read_materials(TableReader r, Problem& p, const std::filesystem::path& deck_dir) {
  p.materials.clear();
  Material v;
  v.name = "void";
  v.is_void = true;
  p.materials.push_back(v);
  if (!r.input() || r.input()->empty()) {
    r.diagnostics().error(r.input(), "materials: at least one [materials.NAME] table is required");
    return;
  }
  for (const auto& e : in_deck_order(*r.input(), r.diagnostics().file())) {
    const std::string key = r.key_path(e.name);
    if (e.name == "void") {
      r.fail(e.name, key + ": \"void\" is reserved (the built-in empty material)");
      r.node(e.name);
      continue;
    }
    if (!valid_name(e.name)) {
      r.fail(e.name, key + ": material names may use only a-z, 0-9 and _");
      r.node(e.name);
      continue;
    }
    TableReader m = r.table(e.name);
    if (!m.input()) continue;
    if (!m.has("eos"))
      m.fail("eos", m.key_path("eos") +
                        ": required key is missing (one of ideal_gas, "
                        "stiffened_gas, mie_gruneisen, linear_mie_gruneisen, "
                        "tillotson, sesame)");
    const auto eos_name = m.optional_string("eos", kEosNames);
    Material mat;
    mat.name = e.name;
    if (eos_name) {
      const std::size_t before = m.diagnostics().messages().size();
      if (auto model = read_eos(m, *eos_name, deck_dir)) {
        mat.eos = *model;
        if (m.diagnostics().messages().size() == before) check_reference_state(m, mat.eos);
      }
    }
    // Optional sub-tables: read (and echoed) only when present; absent = no strength / no
    // spall criterion (a fluid).
    if (m.has("strength"))
      mat.strength = read_strength(m.table("strength"));
    else
      m.node("strength");
    if (m.has("damage"))
      mat.spall_strength = read_damage(m.table("damage"));
    else
      m.node("damage");
    if (auto ps = m.optional_string("parameter_set")) mat.parameter_set = *ps;
    read_tags(m, mat);
    if (m.has("porosity"))
      mat.porosity = read_porosity(m.table("porosity"), mat);
    else
      m.node("porosity");
    if (eos_name) m.finish();  // an unknown EOS makes every parameter look unknown
    p.materials.push_back(std::move(mat));
  }
  r.finish();
}

}  // namespace crater::setup
