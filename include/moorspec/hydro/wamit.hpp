// WAMIT numeric-output exchange: readers and writers of .1 .2 .3 .4 .7 .8 .9 .hst .frc .mmx and
// the second-order QTF files .10d/.11d/.12d and .10s/.11s/.12s, the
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

#include "moorspec/hydro/hydro.hpp"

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
  bool read_drift = true;           ///< read stem.7 / stem.8 / stem.9 when present
  bool read_qtf = true;             ///< read stem.12d (else .11d, .10d) and stem.12s (...) when present
  bool read_mmx = true;             ///< read stem.mmx when present
  bool read_reference_rao = true;   ///< read stem.4 when present
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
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
enum class ModeFile { haskind_2, diffraction_3, rao_4, drift_momentum_8, drift_pressure_9, drift_control_surface_7 };

RadiationData read_radiation(const std::string& path, const ReadOptions& options = {});
ModeGridData read_mode_grid(const std::string& path, ModeFile kind,
                            const ReadOptions& options = {});
/// .hst: dimensional C, kept as read (not symmetrised).
Mat6 read_hydrostatics(const std::string& path, const ReadOptions& options = {});
/// .frc, IALTFRC = 2 (dimensional matrices) or 1 (VCG and radii of gyration; the mass matrix
/// then needs the mass: pass `mass_kg` = rho * volume, else mass_matrix stays empty).
ForceControlData read_force_control(const std::string& path,
                                    std::optional<double> mass_kg = std::nullopt);

/// A second-order QTF file (.10d/.11d/.12d or .10s/.11s/.12s): rows
/// `PER1 PER2 BETA1 BETA2 I |F| phase Re Im`, F = rho g L^(1 + [I rot]) Fbar per unit amplitude
/// product. One triangle of (PER1, PER2) suffices: the missing partner is completed as
/// F-(w2, w1, b2, b1) = conj F-(w1, w2, b1, b2) (difference) or F+(w2, w1, b2, b1) = F+(...)
/// (sum). Where both partners are stored they must agree within 1e-3 of the mode's largest |F|
/// (else InputError naming both lines). InputError (file and line) for a malformed row, a
/// limit period, a duplicate row, a mode index 0, and for an entry missing with its partner.
/// Negative indices (body-axes moments) are skipped with a note.
QuadraticTransferFunction read_qtf(const std::string& path, QtfKind kind, const ReadOptions& options = {});

/// Contents of a .mmx file (WAMIT FORCE output "OPTN.MMX", one block per body). Layout as
/// written by WAMIT v7 (docs/hydro-format.md §.mmx): title; "Gravity: g  Length scale: L";
/// "NBODY = n  IALTFRC = k"; per body "... for body N = b  IALTFRCN = k", "Volumes (VOLX,VOLY,
/// VOLZ): v v v", "Center of Buoyancy (Xb,Yb,Zb): x y z", "Center of Gravity: (Xg,Yg,Zg) x y z",
/// then either "Normalized mass matrix:" with rows `I J MASS(I,J)/RHO`, or "External force
/// matrices:" with rows `I J mass damping stiffness`.
struct MassMatrixFileData {
  double gravity_m_s2 = std::numeric_limits<double>::quiet_NaN();  ///< "Gravity:" [m/s^2]
  double length_scale_m = std::numeric_limits<double>::quiet_NaN();  ///< "Length scale:" [m]
  int body_count = 0;  ///< NBODY
  int ialtfrc = 0;     ///< IALTFRC (0 when not stated)
  struct Body {
    int number = 0;    ///< N
    int ialtfrcn = 0;  ///< IALTFRCN (0 when not stated)
    std::optional<Vec3> volumes_m3;            ///< (VOLX, VOLY, VOLZ) [m^3]
    std::optional<Vec3> centre_of_buoyancy_m;  ///< [m]
    std::optional<Vec3> centre_of_gravity_m;   ///< [m]
    /// MASS(I,J)/RHO as written (modes 1..6) [m^3, m^4, m^5 for ULEN = 1].
    std::optional<Mat6> normalised_mass;
    /// "External force matrices" rows as written (mass, damping, stiffness). Their
    /// normalisation is not documented in the sources available to moorspec: kept raw, not used.
    std::optional<std::array<Mat6, 3>> external_matrices_as_written;
  };
  std::vector<Body> bodies;
  std::vector<std::string> notes;
};

/// Reads a .mmx file; InputError (file, line) for malformed numbers, a matrix row outside a
/// matrix block, a duplicate (I, J), a missing body block or an incomplete 6x6 block.
MassMatrixFileData read_mass_matrix_file(const std::string& path);

/// Reads the database FILE_STEM.{1,2,3,4,7,8,9,12d,12s,hst,frc,mmx,json,pot} (whichever exist; .1 is
/// required). Grids must agree between files (InputError otherwise); the QTFs keep their own
/// (w1, w2) grid (second-order runs use fewer frequencies). QTF: .12d (direct method) is
/// preferred over .11d (indirect) and .10d (quadratic part only), likewise .12s > .11s > .10s.
/// Mass: the .mmx mass matrix (what WAMIT used, rho times MASS/RHO, ULEN = 1 only) wins over the
/// .frc (which for IALTFRC = 1 cannot give the mass without the displacement); a note records
/// when both give one and they differ by more than 1e-4 of the largest |M_ij|. External damping
/// and stiffness come from the .frc only.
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
  bool write_mmx = false;          ///< write_database also writes stem.mmx (mass matrix)
  /// True when every field is usable; otherwise false with "Struct::field = value: rule" in
  /// *why (if non-null). The entry points taking these options call it (core/option_check.hpp).
  bool is_valid(std::string* why) const;
};

/// Writes stem.1 (+ .3, .2, .4, .7, .8, .9, .12d, .12s, .hst, .frc when the database has them;
/// .mmx only when WriteOptions::write_mmx) and stem.json
/// if options.sidecar is set. Values are non-dimensionalised with db.rho_kg_m3, db.g_m_s2 and
/// db.ulen_m. Files are WAMIT-conformant (periods, non-dimensional values, limit
/// rows with 4 columns, full 6x6 pairs except exact zeros, headings in degrees).
void write_database(const std::string& stem, const HydroDatabase& db,
                    const WriteOptions& options = {});
void write_radiation(const std::string& path, const HydroDatabase& db, const WriteOptions& options = {});
/// One .2/.3/.4/.7/.8/.9 file from `table` on the grid of `db`; for .9, `body_axes` (if given and
/// not empty) adds the negative-index rows (moments in body axes).
void write_mode_grid(const std::string& path, const HydroDatabase& db, const ModeTable& table,
                     ModeFile kind, const WriteOptions& options = {},
                     const ModeTable* body_axes = nullptr);
void write_hydrostatics(const std::string& path, const HydroDatabase& db,
                        const WriteOptions& options = {});
/// One QTF file from `qtf` (dimensional) in WAMIT's non-dimensional form with db's rho, g, ULEN:
/// the triangle w1 >= w2 (PER1 <= PER2) per heading pair when `triangle_only`, else the full
/// square. Rows `PER1 PER2 BETA1 BETA2 I |F| phase Re Im`.
void write_qtf(const std::string& path, const HydroDatabase& db, const QuadraticTransferFunction& qtf,
               const WriteOptions& options = {}, bool triangle_only = true);
/// A one-body .mmx with db's mass matrix ("Normalized mass matrix", MASS/RHO), volume, CoB and
/// CoG (zeros when unknown). ModelError without a mass matrix or for ULEN != 1 (the length-scale
/// normalisation of .mmx is not established).
void write_mass_matrix_file(const std::string& path, const HydroDatabase& db);
/// IALTFRC = 2 .frc with mass, external damping and stiffness (zeros when absent).
void write_force_control(const std::string& path, const HydroDatabase& db);

}  // namespace moorspec::wamit
