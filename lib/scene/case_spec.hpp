// ridgedem/scene/case_spec.hpp — a case as plain data (no file-format types): what to simulate and output.
// Built from the schema-resolved CaseValues (case_schema.hpp); io/case_reader.hpp produces those from TOML.
// The generic `values` stay attached so that later sections can be read without new conversion code.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/particle_state.hpp"
#include "core/types.hpp"
#include "scene/case_schema.hpp"
#include "scene/fidelity.hpp"
#include "scene/resolve.hpp"
#include "scene/ridging_setup.hpp"

namespace ridgedem::scene {

// Every field is filled from the schema-resolved values: defaults live in the schema (case_schema.cpp) only.
struct CaseInfo {
  std::string name, description, set;
  double lambda = 0.0;
};

struct RunSpec {
  std::optional<double> dt;  ///< [s]; nullopt = "auto"
  double dt_safety = 0.0;
  bool allow_unstable = false;
  std::string stable_step;   ///< run.stable_step: "spectral" | "bound"
  double stable_step_interval = 0.0;  ///< run.stable_step_interval [s]: the estimate repeated during the run
  int damping_iterations = 0;         ///< run.damping_iterations (run.damping_velocity is in the beam options)
  double ledger_tolerance = 0.0;  ///< from the schema (run.ledger_tolerance)
  double duration = 0.0;     ///< [s]
  std::uint64_t seed = 0;
  int threads = 0;           ///< 0 = OpenMP default
};

struct WaterSpec {
  bool enabled = false;
  double density = 0.0;             ///< [kg m^-3]
  double level = 0.0;               ///< [m]
  double drag_coefficient = 0.0;
  int drag_interval = 1;            ///< [steps]
};

struct GravitySpec {
  double g = 0.0;                   ///< [m s^-2]
  Vec3 direction = Vec3::Zero();    ///< unit vector
  Vec3 vector() const { return g * direction; }
};

enum class ShapeKind : std::uint8_t { box, prism, obj };

struct BodySpec {
  std::string name;                 ///< label ("body[i]" if the case gave none)
  ShapeKind shape = ShapeKind::box;
  Vec3 size = Vec3::Zero();         ///< box edge lengths [m]
  std::vector<Vec2> polygon;        ///< prism cross-section, counter-clockwise [m]
  double thickness = 0.0;           ///< prism height [m]
  std::string obj_file;             ///< absolute or relative to CaseSpec::base_dir
  std::string obj_object;
  bool anchor_centroid = true;      ///< position places the centroid (else the shape's own origin)
  Vec3 position = Vec3::Zero();     ///< [m]
  Quat orientation = Quat::Identity();  ///< from orientation_axis / orientation_angle
  Vec3 velocity = Vec3::Zero();     ///< [m s^-1]
  Vec3 angular_velocity = Vec3::Zero();  ///< [rad s^-1], world frame
  double density = 0.0;             ///< [kg m^-3]
  Motion motion = Motion::free;
};

struct OutputSpec {
  double series_interval = 0.0;     ///< [s]; 0 = every step
  double snapshot_interval = 0.0;   ///< [s]; 0 = first and last only
  std::int64_t checkpoint_every = 0;        ///< [steps]; 0 = off
  double checkpoint_wall_interval = 0.0;    ///< wall-clock [s]; 0 = off
  std::string checkpoint_file;      ///< "" = default next to the result
  bool xdmf = false;
  bool vertices = false;
};

/// The [ridging] + [ice] + [contact] sections, resolved ("auto" values computed).
struct RidgingCase {
  RidgingParams params;              ///< seed = run.seed; water from [water]
  std::vector<double> profile_delta; ///< [m]
  double profile_bin = 0.0;          ///< [m]
};

/// One [[floe]] table, resolved ("auto" values computed; the tessellation in the floe's own frame).
struct FloeCase {
  std::string name;                  ///< label ("floe[i]" if the case gave none)
  FloeSpec floe;                     ///< tessellation, pose, density, material, motion, velocity
  bonds::BeamSetOptions beam_options;///< damping model + ratio, criterion, softening (equal across floes)
};

/// [contact] for a case without [ridging] ([[floe]] and/or [[body]]). k_v, skin: resolve() (with floes) or the
/// lattice rules of build_scene; a_ref = 0: "auto" (scene/resolve.hpp).
struct ContactCase {
  contact::ContactParams params;
  double skin_ratio = 0.0;
};

struct CaseSpec {
  CaseInfo info;
  RunSpec run;
  WaterSpec water;
  GravitySpec gravity;
  std::vector<BodySpec> bodies;
  std::optional<RidgingCase> ridging;
  std::vector<FloeCase> floes;
  std::optional<ContactCase> contact;  ///< set when [contact] applies outside [ridging] (floes, or given)
  OutputSpec output;

  CaseValues values;       ///< every resolved value (defaults included; "auto" kept as the word)
  std::vector<AutoValue> autos;  ///< the value rules resolve() applied (build_scene adds the lattice rules)
  FidelityResolution fidelity;   ///< what run.fidelity changed (apply_fidelity, called by io's case reader)
  std::string base_dir;    ///< folder of the case file (relative paths inside the case refer to it)
  std::string source;      ///< case file path or "<string>"
};

/// Cell size d̄ of [[floe]] table `index` of resolved values: the number, or "auto" = 1.5 × thickness [m].
double floe_cell_size(const CaseValues& values, std::size_t index);

/// Converts resolved values (Schema::resolve already applied) into the typed spec and applies the cross-key
/// checks that the schema cannot express (non-zero axes and directions, xdmf needs vertices). Throws InputError.
CaseSpec case_spec_from_values(CaseValues values, std::string base_dir, std::string source);

}  // namespace ridgedem::scene
