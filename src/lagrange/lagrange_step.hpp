#pragma once
// The Lagrange phase on the staggered grid (predictor-corrector, as CloverLeaf/HEMP):
//   predictor: half-step volume change with u^n -> half-step energies and pressures;
//   accelerate: u^{n+1} = u^n + dt F(p^{n+1/2} + q) / m_node;
//   corrector: volume change with (u^n + u^{n+1})/2 and the same p^{n+1/2} + q, so the internal
//   energy gained equals the kinetic energy lost to round-off (compatible energy).
// Face volume fluxes are A_face * (mean normal velocity of its two nodes) * dt, with RZ areas
// 2 pi r dz and pi (r1^2 - r0^2): the "volume-consistent" RZ forces, exact for homologous flow.
//
// Mixed cells: the cell's volume change is shared between its materials in proportion to their
// compressibility f_m / (rho_m c_m^2) (equal pressure increments); with void present, by the rules
// of lagrange/volume_share.hpp (void closes before the materials compress; materials relax toward
// zero pressure first; an opening is shared by volume with material not under compression). The
// pressure that drives the nodes is the volume-fraction average; the difference between the nodes'
// work p dV and the materials' sum p_m dV_m is shared by mass, so the total energy is conserved
// exactly.
#include <vector>

#include "core/workspace.hpp"
#include "setup/problem.hpp"
#include "state/boundary.hpp"

namespace crater {

// Nodal masses: a quarter of each adjacent cell's mass (ghosts included, except those beyond an
// absorbing side).
void compute_node_mass(const Mesh& mesh, const Boundaries& bc, const State& s, bool area_weighted,
                       Workspace& ws);
// Volume swept by every face over dt with the mean of velocity sets a and b (extended range).
void compute_face_fluxes(const Mesh& mesh, double dt, const std::vector<double>& ua,
                         const std::vector<double>& va, const std::vector<double>& ub,
                         const std::vector<double>& vb, Workspace& ws);
// Predictor: half-step density, energy and pressure of every material (ws.mat[m].*_half), and the
// half-step driving pressure ws.p_force. Needs the face fluxes of u^n over dt/2.
void lagrange_predict(const std::vector<Material>& materials, const Mesh& mesh, const State& s,
                      double dt_half, Workspace& ws);
// Nodal acceleration with ws.p_force + q: writes ws.u1, ws.v1 (boundary conditions applied).
void accelerate(const Mesh& mesh, const Boundaries& bc, const State& s, double dt,
                bool area_weighted, Workspace& ws);
// The nodes' velocities weighted as the forces were (area-weighted: by node_mass /
// node_area_mass), as face fluxes: their divergence times the cell pressure is the work the cell
// did on its nodes, so the corrector's energy matches the kinetic energy exactly. Volume-
// consistent forces: the volume fluxes themselves.
void compute_work_fluxes(const Mesh& mesh, double dt, const std::vector<double>& ua,
                         const std::vector<double>& va, const std::vector<double>& ub,
                         const std::vector<double>& vb, bool area_weighted, Workspace& ws);
// Corrector: final energies and densities; material fractions become relative to the Lagrangian
// cell volume ws.vol_pre. Needs the face fluxes of (u^n + u^{n+1})/2 over dt.
// Solids: their deviatoric work (lagrange/deviatoric.hpp) with the stress of the step's start.
// Returns the first interior cell (m.cell index) holding material whose Lagrangian volume, or a
// material's share of it, is zero or negative (the cell turned inside out: a node outran the
// time step), else -1; NaN is left to the end-of-step check, which names it as non-finite.
[[nodiscard]] long lagrange_correct(const std::vector<Material>& materials, const Mesh& mesh,
                                    bool area_weighted, double dt, State& s, Workspace& ws);

}  // namespace crater
