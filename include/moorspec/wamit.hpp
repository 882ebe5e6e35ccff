// WAMIT numeric-output exchange: readers and writers of .1 .2 .3 .4 .8 .9 .hst .frc, the
// non-dimensionalisation of WAMIT manual ch. 3/ch. 15 (notes/wamit-format.md §3), and a small
// JSON sidecar (stem.json) describing a database (depth, draft, hull, solver).
//
// Every reader throws InputError naming the file and line for a malformed line, a NaN/inf value,
// a mode index out of range or an inconsistent grid. Layouts and pitfalls: docs/hydro-format.md.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/hydro.hpp"

namespace moorspec::wamit {

/// What the first column of a numeric file holds (HAMS follows Output_frequency_type,
/// pitfall 6). WAMIT always writes the period.
enum class FirstColumn {
  period_s,     ///< WAMIT: period [s]; -1 -> omega = 0, 0 -> omega = inf
  omega_rad_s,  ///< angular frequency [rad/s] (HAMS Output_frequency_type 3)
};

/// Which program wrote the files; decides what is trusted.
enum class Producer {
  wamit,  ///< genuine WAMIT (or moorspec's own BEM): every file is conformant
  hams,   ///< HAMS "WAMIT format": .1/.3/.hst fine, .4 is i*xi/(rho g) (pitfall 4)
};

/// Port/starboard symmetry of the hull.
enum class Symmetry {
  detect,        ///< symmetric if A, B couple no symmetric with an antisymmetric mode,
                 ///< X2, X4, X6 vanish at beta = 0 and pi, and X(beta) = S X(-beta) where
                 ///< both are stored (each within 1 % of its class scale), or the sidecar says so
  symmetric,     ///< declared symmetric
  not_symmetric  ///< declared asymmetric (no completion)
};

/// How a HAMS .4 is treated (only with Producer::hams).
enum class HamsRao {
  reject,   ///< InputError: the file is not a WAMIT .4
  convert,  ///< xi_W = -i rho g * value (inverse of HAMS SolveMotion.f90 scaling, ULEN = 1)
  ignore,   ///< skip the file
};

/// Options of the readers. Defaults reproduce WAMIT's own defaults.
struct ReadOptions {
  double ulen_m = 1.0;                       ///< WAMIT ULEN (GDF line 2) [m], > 0
  double rho_kg_m3 = units::rho_seawater_kg_m3;  ///< density used to dimensionalise [kg/m^3]
  double g_m_s2 = units::gravity_m_s2;       ///< gravity used to dimensionalise [m/s^2]
  /// Water depth [m] (+inf deep) when the files do not state it; NaN: take it from the
  /// sidecar (stem.json) or an IALTPOT=2 stem.pot (HBOT line), else leave it unknown.
  double water_depth_m = std::numeric_limits<double>::quiet_NaN();
  FirstColumn first_column = FirstColumn::period_s;
  Producer producer = Producer::wamit;
  HamsRao hams_rao = HamsRao::reject;
  Symmetry symmetry = Symmetry::detect;
  int body = 1;  ///< which body of a multibody file to extract (modes 6(body-1)+1 .. 6 body)
  bool read_drift = true;           ///< read stem.8 / stem.9 when present
  bool read_reference_rao = true;   ///< read stem.4 when present
};

// --- non-dimensionalisation (notes §3) --------------------------------------------------------

/// 1 for translations (surge, sway, heave), 2 for rotations, from the WAMIT index i >= 1
/// (class mod(i-1, 6), so multibody and generalised indices scale like their base mode).
int mode_class(int wamit_index);
/// Scale of A: rho L^k, k = 3 + [i rot] + [j rot] (B additionally times omega).
double added_mass_scale(int i, int j, double rho, double ulen);
/// Scale of C: rho g L^k, k = 2 + [i rot] + [j rot].
double stiffness_scale(int i, int j, double rho, double g, double ulen);
/// Scale of X per unit amplitude: rho g L^(2 + [i rot]).
double excitation_scale(int i, double rho, double g, double ulen);
/// Scale of RAO per unit amplitude: L^(-[i rot]).
double rao_scale(int i, double ulen);
/// Scale of mean drift per unit amplitude squared: rho g L^(1 + [i rot]).
double drift_scale(int i, double rho, double g, double ulen);

// --- file-level data --------------------------------------------------------------------------

/// Contents of a .1 file, dimensional, sorted by ascending omega.
struct RadiationData {
  std::vector<double> omega_rad_s;
  std::vector<Mat6> added_mass, radiation_damping;
  std::optional<Mat6> added_mass_zero_frequency, added_mass_infinite_frequency;
};

/// Contents of a .2/.3/.4/.8/.9 file on its (omega, beta) grid, dimensional, omega ascending,
/// beta normalised to [0, 2 pi) ascending with duplicates (e.g. -180 and +180) merged.
struct ModeGridData {
  std::vector<double> omega_rad_s;
  std::vector<double> heading_rad;
  ModeTable table;
  ModeTable body_axes;  ///< .9 only: negative indices (moments in body axes), modes 4..6
  std::vector<std::string> notes;  ///< e.g. merged duplicate headings, skipped beta1 != beta2
};

/// Contents of a .frc file.
struct ForceControlData {
  int ialtfrc = 0;                  ///< 1 or 2
  std::optional<double> rho_kg_m3;  ///< IALTFRC=2 RHO line
  Vec3 centre_of_gravity_m = Vec3::Zero();  ///< XCG (IALTFRC=2) or (0, 0, VCG) (IALTFRC=1)
  std::optional<Mat6> mass_matrix, external_damping, external_stiffness;
  std::optional<Mat3> radii_of_gyration_m;  ///< IALTFRC=1 XPRDCT [m]
};

/// Which quantity a mode-grid file holds (selects column layout and scaling).
enum class ModeFile { haskind_2, diffraction_3, rao_4, drift_momentum_8, drift_pressure_9 };

RadiationData read_radiation(const std::string& path, const ReadOptions& options = {});
ModeGridData read_mode_grid(const std::string& path, ModeFile kind,
                            const ReadOptions& options = {});
/// .hst: dimensional C, kept as read (not symmetrised).
Mat6 read_hydrostatics(const std::string& path, const ReadOptions& options = {});
/// .frc, IALTFRC = 2 (dimensional matrices) or 1 (VCG and radii of gyration; the mass matrix
/// then needs the mass: pass `mass_kg` = rho * volume, else mass_matrix stays empty).
ForceControlData read_force_control(const std::string& path,
                                    std::optional<double> mass_kg = std::nullopt);

/// Reads the database FILE_STEM.{1,2,3,4,8,9,hst,frc,json,pot} (whichever exist; .1 is
/// required). Grids must agree between files (InputError otherwise).
HydroDatabase read_database(const std::string& stem, const ReadOptions& options = {});

// --- JSON sidecar -----------------------------------------------------------------------------

/// stem.json: what a database is, so the solver can pick by draft and depth.
struct Sidecar {
  double water_depth_m = std::numeric_limits<double>::infinity();  ///< +inf deep [m]
  std::optional<double> draft_m;         ///< mean draft [m]
  std::optional<double> displacement_t;  ///< [t] mass (gives the IALTFRC=1 mass matrix)
  std::optional<double> displaced_volume_m3;   ///< [m^3]
  std::optional<Vec3> centre_of_gravity_m;     ///< [m] database axes
  std::optional<Vec3> centre_of_buoyancy_m;    ///< [m] database axes
  std::string hull;                      ///< hull / loading condition name
  std::string solver;                    ///< e.g. "WAMIT 6.314", "moorspec-bem 0.1"
  std::string solver_version;
  double ulen_m = 1.0;
  double rho_kg_m3 = units::rho_seawater_kg_m3;
  double g_m_s2 = units::gravity_m_s2;
  bool port_starboard_symmetric = false;
  std::string notes;
};

/// Reads and validates stem.json (keys: water_depth_m (number or "infinite"), draft_m,
/// displacement_t, displaced_volume_m3, centre_of_gravity_m, centre_of_buoyancy_m, hull, solver,
/// solver_version, ulen_m, rho_kg_m3, g_m_s2, port_starboard_symmetric, notes). Unknown keys
/// are errors. read_database() requires the sidecar's ulen/rho/g to equal the read options.
Sidecar read_sidecar(const std::string& path);
void write_sidecar(const std::string& path, const Sidecar& sidecar);

// --- writers ----------------------------------------------------------------------------------

/// Options of the writers.
struct WriteOptions {
  int significant_digits = 7;  ///< E format mantissa digits (WAMIT v7 writes 7)
  bool header_line = false;    ///< NUMHDR = 1 style text line first
  std::optional<Sidecar> sidecar;  ///< written as stem.json by write_database when set
};

/// Writes stem.1 (+ .3, .2, .4, .8, .9, .hst, .frc when the database has them) and stem.json
/// if options.sidecar is set. Values are non-dimensionalised with db.rho_kg_m3, db.g_m_s2 and
/// db.ulen_m. Files are WAMIT-conformant (periods, non-dimensional values, limit
/// rows with 4 columns, full 6x6 pairs except exact zeros, headings in degrees).
void write_database(const std::string& stem, const HydroDatabase& db,
                    const WriteOptions& options = {});
void write_radiation(const std::string& path, const HydroDatabase& db, const WriteOptions& options = {});
/// One .2/.3/.4/.8/.9 file from `table` on the grid of `db`; for .9, `body_axes` (if given and
/// not empty) adds the negative-index rows (moments in body axes).
void write_mode_grid(const std::string& path, const HydroDatabase& db, const ModeTable& table,
                     ModeFile kind, const WriteOptions& options = {},
                     const ModeTable* body_axes = nullptr);
void write_hydrostatics(const std::string& path, const HydroDatabase& db,
                        const WriteOptions& options = {});
/// IALTFRC = 2 .frc with mass, external damping and stiffness (zeros when absent).
void write_force_control(const std::string& path, const HydroDatabase& db);

}  // namespace moorspec::wamit
