#include "io/snapshot_hdf5.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/hdf5_util.hpp"

namespace crater::io {

namespace {

using h5::check;
using h5::Handle;
using h5::write_dataset;
using h5::write_string_attr;

std::string sanitize(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out.empty() ? std::string("material") : out;
}

// Loops over interior cells in output order (row-major, y slowest).
template <class F>
void for_cells(const Mesh& mesh, std::span<double> out, F&& f) {
  std::size_t k = 0;
  for (int j = 0; j < mesh.ny; ++j)
    for (int i = 0; i < mesh.nx; ++i) out[k++] = f(mesh.cell(i, j), i, j);
}

}  // namespace

SnapshotWriter::SnapshotWriter(std::filesystem::path outdir, const Problem& problem)
    : outdir_(std::move(outdir)), mesh_(problem.mesh), problem_name_(problem.name) {
  std::filesystem::create_directories(outdir_ / "snapshots");
  for (std::size_t m = 0; m < problem.materials.size(); ++m) {
    std::string tag = m == 0 ? std::string("void") : sanitize(problem.materials[m].name);
    for (const auto& t : tags_)
      if (t == tag)
        tag.append("_").append(std::to_string(m));  // keep names unique after sanitising
    tags_.push_back(tag);
  }
  buffer_.assign(mesh_.interior_cells(), 0.0);
  build_standard_fields(problem.materials);
}

void SnapshotWriter::build_standard_fields(const std::vector<Material>& materials) {
  const bool rz = mesh_.axisymmetric();
  const std::size_t nmat = tags_.size();

  // Cell mixture density = total mass / volume = sum_m vf_m rho_m (void carries no mass).
  add_cell_field("density", "kg/m^3",
                 [nmat](const State& s, const Mesh& mesh, std::span<double> out) {
                   for_cells(mesh, out, [&](std::size_t c, int, int) {
                     double rho = 0.0;
                     for (std::size_t m = 1; m < nmat; ++m) rho += s.mat[m].vf[c] * s.mat[m].rho[c];
                     return rho;
                   });
                 });
  add_cell_field("pressure", "Pa", [](const State& s, const Mesh& mesh, std::span<double> out) {
    for_cells(mesh, out, [&](std::size_t c, int, int) { return s.pressure[c]; });
  });
  // Mass-weighted mixture energy sum vf rho e / sum vf rho; 0 where the cell holds no mass.
  add_cell_field("sie", "J/kg", [nmat](const State& s, const Mesh& mesh, std::span<double> out) {
    for_cells(mesh, out, [&](std::size_t c, int, int) {
      double mass = 0.0, energy = 0.0;
      for (std::size_t m = 1; m < nmat; ++m) {
        const double mm = s.mat[m].vf[c] * s.mat[m].rho[c];
        mass += mm;
        energy += mm * s.mat[m].sie[c];
      }
      return mass > 0.0 ? energy / mass : 0.0;
    });
  });
  // Cell-centred velocity: the plain average of the cell's four node velocities.
  auto node_average = [](const std::vector<double> State::*comp) {
    return [comp](const State& s, const Mesh& mesh, std::span<double> out) {
      const auto& w = s.*comp;
      for_cells(mesh, out, [&](std::size_t, int i, int j) {
        return 0.25 * (w[mesh.node(i, j)] + w[mesh.node(i + 1, j)] + w[mesh.node(i, j + 1)] +
                       w[mesh.node(i + 1, j + 1)]);
      });
    };
  };
  add_cell_field(rz ? "velocity_r" : "velocity_x", "m/s", node_average(&State::u));
  add_cell_field(rz ? "velocity_z" : "velocity_y", "m/s", node_average(&State::v));

  for (std::size_t m = 0; m < nmat; ++m)
    add_cell_field("volume_fraction_" + tags_[m], "1",
                   [m](const State& s, const Mesh& mesh, std::span<double> out) {
                     for_cells(mesh, out, [&](std::size_t c, int, int) { return s.mat[m].vf[c]; });
                   });
  // Per-material state is meaningful only where the material is present; 0 elsewhere so stale
  // values in absent materials never reach the plots.
  auto per_material = [&](std::size_t m, const std::string& name, const std::string& units,
                          auto value) {
    add_cell_field(name + "_" + tags_[m], units,
                   [m, value](const State& s, const Mesh& mesh, std::span<double> out) {
                     for_cells(mesh, out, [&](std::size_t c, int, int) {
                       return s.mat[m].vf[c] > 0.0 ? value(s.mat[m], c) : 0.0;
                     });
                   });
  };
  for (std::size_t m = 1; m < nmat; ++m)
    per_material(m, "density", "kg/m^3",
                 [](const MaterialState& ms, std::size_t c) { return ms.rho[c]; });
  for (std::size_t m = 1; m < nmat; ++m)
    per_material(m, "sie", "J/kg",
                 [](const MaterialState& ms, std::size_t c) { return ms.sie[c]; });
  // Temperature from each material's EOS (its documented convention, docs/eos.md).
  for (std::size_t m = 1; m < nmat; ++m)
    per_material(m, "temperature", "K",
                 [eos = materials[m].eos](const MaterialState& ms, std::size_t c) {
                   return eos::temperature(eos, ms.rho[c], ms.sie[c]);
                 });
  // Solids: damage and equivalent plastic strain (and its rate).
  for (std::size_t m = 1; m < nmat; ++m) {
    if (!materials[m].strength) continue;
    per_material(m, "damage", "1", [](const MaterialState& ms, std::size_t c) {
      return ms.has_strength() ? ms.damage[c] : 0.0;
    });
    per_material(m, "plastic_strain", "1", [](const MaterialState& ms, std::size_t c) {
      return ms.has_strength() ? ms.eps_p[c] : 0.0;
    });
    per_material(m, "plastic_strain_rate", "1/s", [](const MaterialState& ms, std::size_t c) {
      return ms.has_strength() ? ms.eps_rate[c] : 0.0;
    });
    // Porous solids: the POREQST intermediate-surface density (rho0 virgin, rho_s compacted).
    if (materials[m].porosity)
      per_material(m, "intermediate_density", "kg/m^3", [](const MaterialState& ms, std::size_t c) {
        return ms.has_strength() ? ms.rho_i[c] : 0.0;
      });
  }
}

void SnapshotWriter::add_cell_field(std::string name, std::string units, CellField fn) {
  // Every snapshot the index lists must hold every listed field.
  if (!records_.empty()) throw std::logic_error("snapshot: add fields before the first write");
  if (sanitize(name) != name)
    throw std::invalid_argument("snapshot: bad field name '" + name + "'");
  for (const auto& f : fields_)
    if (f.info.name == name)
      throw std::invalid_argument("snapshot: duplicate field '" + name + "'");
  fields_.push_back({{std::move(name), std::move(units)}, std::move(fn)});
}

std::vector<CellFieldInfo> SnapshotWriter::cell_fields() const {
  std::vector<CellFieldInfo> out;
  for (const auto& f : fields_) out.push_back(f.info);
  return out;
}

std::string snapshot_file_name(std::size_t index) {
  return fmt::format("snapshots/snapshot_{:05d}.h5", index);
}

std::filesystem::path SnapshotWriter::write(const State& state) {
  if (state.mat.size() != tags_.size())
    throw std::invalid_argument("snapshot: state has " + std::to_string(state.mat.size()) +
                                " materials, problem " + std::to_string(tags_.size()));
  const std::string rel = snapshot_file_name(records_.size());
  const auto path = outdir_ / rel;
  const auto tmp = temp_path_for(path);
  const bool rz = mesh_.axisymmetric();
  try {
    Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                "cannot create " + tmp.string());
    h5::write_double_attr(file.id, "time", state.time);
    h5::write_int_attr(file.id, "step", state.step);
    write_string_attr(file.id, "geometry", to_string(mesh_.geometry));
    write_string_attr(file.id, "problem", problem_name_);
    h5::write_int_attr(file.id, "nx", mesh_.nx);
    h5::write_int_attr(file.id, "ny", mesh_.ny);

    // Interior node coordinates start at padded index NG.
    const hsize_t nxn = static_cast<hsize_t>(mesh_.nx) + 1,
                  nyn = static_cast<hsize_t>(mesh_.ny) + 1;
    write_dataset(file.id, rz ? "r_nodes" : "x_nodes", "m", std::span(&nxn, 1), &mesh_.xn[NG]);
    write_dataset(file.id, rz ? "z_nodes" : "y_nodes", "m", std::span(&nyn, 1), &mesh_.yn[NG]);

    const hsize_t dims[2] = {static_cast<hsize_t>(mesh_.ny), static_cast<hsize_t>(mesh_.nx)};
    for (const auto& f : fields_) {
      f.fill(state, mesh_, buffer_);
      write_dataset(file.id, f.info.name, f.info.units, dims, buffer_.data());
    }
    check(H5Fflush(file.id, H5F_SCOPE_LOCAL), "flush " + tmp.string());
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  commit_atomic(tmp, path);
  records_.push_back({rel, state.time, state.step});

  XdmfLayout layout;
  layout.nx = mesh_.nx;
  layout.ny = mesh_.ny;
  layout.x_name = rz ? "r_nodes" : "x_nodes";
  layout.y_name = rz ? "z_nodes" : "y_nodes";
  for (const auto& f : fields_) layout.cell_fields.push_back(f.info.name);
  write_xdmf_atomic(xdmf_path(), layout, records_);
  return path;
}

}  // namespace crater::io
