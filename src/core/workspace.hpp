#pragma once
// Scratch arrays of one Simulation, allocated once so the time loop never allocates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/mesh.hpp"

namespace crater {

struct Workspace {
  // Node-sized.
  std::vector<double> u1, v1;     // end-of-step node velocities (the remap's scratch copy of u, v)
  std::vector<double> node_mass;  // Lagrange-phase nodal mass
  // Area-weighted RZ forces: nodal mass per radian-free area (sum of rho dA / 4), the ratio
  // node_mass / node_area_mass, and the face fluxes of that ratio times the velocity, with
  // which the cells' work on the nodes is computed.
  std::vector<double> node_area_mass, node_weight, work_flux_x, work_flux_y;
  std::vector<double>
      vol_flux_x;  // Lagrangian volume swept by face x_node(i) of row j (node(i, j))
  std::vector<double> vol_flux_y;  // ... by face y_node(j) of column i (node(i, j))
  std::vector<double> node_flux;   // momentum remap: nodal mass flux
  std::vector<double> node_mass_pre, node_mass_post;
  std::vector<double> mom_flux_u, mom_flux_v, ke_flux;
  std::vector<double> face_mass_flux;  // momentum remap: total mass flux through each face
  std::vector<double> ke_defect;       // KE the momentum remap lost at each node
  // Remap sweep: bit k set where material k has fluxes through the face (node-indexed like the
  // fluxes); the per-material flux arrays hold meaningful values only there (no zero fill).
  std::vector<std::uint32_t> face_materials;
  std::vector<double> heat_flux_x, heat_flux_y;  // artificial conduction: energy through each face
  // numerics.projectile_slip (state/slip_velocity.hpp; all empty when off): per material, 1 on
  // the projectile's side. Node-sized: the projectile side's mass flux through each face and
  // node of a sweep, its nodal masses before and after the sweep, its momentum fluxes, and each
  // side's velocity (index 0 the rest, 1 the projectile). Cell-sized: the projectile side's
  // mass after the sweep and its volume fraction.
  std::vector<char> slip_side;
  std::vector<double> face_mass_flux_p, node_flux_p, node_mass_pre_p, node_mass_post_p;
  std::vector<double> mom_flux_pu, mom_flux_pv;
  std::array<std::vector<double>, 2> side_u, side_v;
  std::vector<double> cell_mass_post_p, cell_fraction_p;
  // numerics.slip_acceleration = "free" (lagrange/free_slip.hpp; empty otherwise), node-sized:
  // the four cells' side masses, the relative velocity at the start of the step, the weights
  // that give each side's solids their side's velocity (1 - chi and -chi at sliding nodes, 0
  // elsewhere), the interface normal at the sliding nodes, each side's force there, and the work
  // each side did on the relative motion this step; cell-sized: each cell's side masses at the
  // start of the step.
  bool free_slip = false;
  std::vector<double> slip_mass_p, slip_mass_t, slip_du0, slip_dv0, slip_wp, slip_wt;
  std::vector<double> slip_nx, slip_ny;
  std::vector<double> slip_fpx, slip_fpy, slip_ftx, slip_fty;
  std::vector<double> slip_work_p, slip_work_t;
  std::vector<double> slip_cell_mass_p, slip_cell_mass_t;

  // Cell-sized.
  std::vector<double> q_x, q_y;        // directional artificial viscosity
  std::vector<double> p_force;         // cell pressure that drives the nodes
  std::vector<double> vol_pre;         // cell volume at the start of a remap sweep
  std::vector<double> cell_mass_post;  // momentum remap: total cell mass after the sweep
  std::vector<signed char> pure;       // remap: index of the only material in the cell, -1 mixed
  // numerics.q_expansion_interface: 1 in the band near material interfaces, and its work arrays
  // (sized on first use; empty when the option is off).
  std::vector<std::uint8_t> interface_band, band_scratch;
  std::vector<signed char> band_dominant;
  // Solids: the cell's volume-fraction-average deviator (drives the nodes) when any material
  // has strength.
  bool has_strength = false;
  bool strain_partition = false;  // numerics.mixed_strain != "equal" (this step's shares)
  bool strain_laminate = false;   // "laminate": only the shear across the interface is shared
  std::vector<double> dev_xx, dev_yy, dev_xy;
  // "laminate": unit normal of the interface between the solids of a mixed cell (0 elsewhere).
  std::vector<double> shear_nx, shear_ny;

  // Per material, cell-sized: the half-step state of the predictor. Per material, node-sized:
  // face fluxes of one remap sweep (solids also: mass x sxx, syy, sxy, eps_p, damage).
  struct PerMaterial {
    std::vector<double> sie_half, rho_half, p_half;
    std::vector<double> f_vol, f_mass, f_energy;
    std::vector<double> f_sxx, f_syy, f_sxy, f_eps, f_dmg, f_rhoi;
    // Solids: the half-step deviator (predictor) that drives the nodes and does the work.
    std::vector<double> sxx_half, syy_half, sxy_half;
    // Solids: the share of the cell's deviatoric strain rate (lagrange/strain_partition.hpp).
    std::vector<double> strain_share;
  };
  std::vector<PerMaterial> mat;

  // `solid[m]`: material m has a strength model.
  void allocate(const Mesh& mesh, const std::vector<bool>& solid) {
    const std::size_t nmat = solid.size();
    const std::size_t nn = mesh.node_count(), nc = mesh.cell_count();
    for (auto* a :
         {&u1, &v1, &node_mass, &vol_flux_x, &vol_flux_y, &node_flux, &node_mass_pre,
          &node_mass_post, &mom_flux_u, &mom_flux_v, &ke_flux, &ke_defect, &face_mass_flux,
          &node_area_mass, &node_weight, &work_flux_x, &work_flux_y, &heat_flux_x, &heat_flux_y})
      a->assign(nn, 0.0);
    for (auto* a : {&q_x, &q_y, &p_force, &vol_pre, &cell_mass_post}) a->assign(nc, 0.0);
    pure.assign(nc, -1);
    face_materials.assign(nn, 0);
    mat.resize(nmat);
    for (std::size_t k = 0; k < nmat; ++k) {
      PerMaterial& m = mat[k];
      for (auto* a : {&m.sie_half, &m.rho_half, &m.p_half}) a->assign(nc, 0.0);
      for (auto* a : {&m.f_vol, &m.f_mass, &m.f_energy}) a->assign(nn, 0.0);
      if (!solid[k]) continue;
      has_strength = true;
      for (auto* a : {&m.f_sxx, &m.f_syy, &m.f_sxy, &m.f_eps, &m.f_dmg, &m.f_rhoi})
        a->assign(nn, 0.0);
      for (auto* a : {&m.sxx_half, &m.syy_half, &m.sxy_half}) a->assign(nc, 0.0);
      m.strain_share.assign(nc, 1.0);
    }
    if (has_strength)
      for (auto* a : {&dev_xx, &dev_yy, &dev_xy, &shear_nx, &shear_ny}) a->assign(nc, 0.0);
  }

  // Absorbing sides (lagrange/absorbing_boundary.hpp; empty without one), cell-sized: the
  // dashpot impedances of the interior cells along them and the far field's pressure, the
  // initial pressure of every cell (ghosts included).
  std::vector<double> impedance_p, impedance_s, far_pressure;
  void allocate_absorbing(const Mesh& mesh, const std::vector<double>& initial_pressure) {
    impedance_p.assign(mesh.cell_count(), 0.0);
    impedance_s.assign(mesh.cell_count(), 0.0);
    far_pressure = initial_pressure;
  }

  // numerics.projectile_slip: `side`, per material, 1 on the projectile's side
  // (state/slip_velocity.hpp projectile_side).
  void allocate_slip(const Mesh& mesh, std::vector<char> side) {
    const std::size_t nn = mesh.node_count(), nc = mesh.cell_count();
    slip_side = std::move(side);
    for (auto* a : {&face_mass_flux_p, &node_flux_p, &node_mass_pre_p, &node_mass_post_p,
                    &mom_flux_pu, &mom_flux_pv, &side_u[0], &side_u[1], &side_v[0], &side_v[1]})
      a->assign(nn, 0.0);
    for (auto* a : {&cell_mass_post_p, &cell_fraction_p}) a->assign(nc, 0.0);
  }
  void allocate_free_slip(const Mesh& mesh) {
    free_slip = true;
    for (auto* a :
         {&slip_mass_p, &slip_mass_t, &slip_du0, &slip_dv0, &slip_wp, &slip_wt, &slip_nx, &slip_ny,
          &slip_fpx, &slip_fpy, &slip_ftx, &slip_fty, &slip_work_p, &slip_work_t})
      a->assign(mesh.node_count(), 0.0);
    for (auto* a : {&slip_cell_mass_p, &slip_cell_mass_t}) a->assign(mesh.cell_count(), 0.0);
  }
};

}  // namespace crater
