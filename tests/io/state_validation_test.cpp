// validate_state, validate_checkpoint_scalars, validate_packing_geometry and pair_indices:
// a valid state passes, and each kind of damage is refused naming the dataset.
#include "granwave/io/state_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"

namespace granwave {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const StateOrigin kOrigin{"f.h5", "/checkpoint"};

// Three particles in layers 0..2 (the first fixed), particles 10 and 11 touching, with a
// two-value history.
CheckpointRecord three_particles() {
  CheckpointRecord s;
  s.id = {10, 11, 12};
  s.layer = {0, 1, 2};
  s.fixed = {1, 0, 0};
  s.radius = {1e-3, 1e-3, 1e-3};
  s.mass = {8e-6, 8e-6, 8e-6};
  s.inertia = {3e-12, 3e-12, 3e-12};
  s.inv_mass = {0.0, 1.25e5, 1.25e5};
  s.inv_inertia = {0.0, 3e11, 3e11};
  for (auto* v : {&s.position, &s.velocity, &s.angular_velocity, &s.force, &s.torque, &s.position0,
                  &s.rotation})
    v->assign(9, 0.5);
  s.history_size = 2;
  s.owner_id = {10, 11};
  s.partner_id = {11, 10};
  s.shift = std::vector<double>(6, 0.0);
  s.touching = {1, 1};
  s.history = {0.1, 0.2, -0.1, -0.2};
  return s;
}

// The FileError's object when `damage` is applied to a valid state, or "" if accepted.
std::string refused_object(const std::function<void(CheckpointRecord&)>& damage, int layers = 3) {
  CheckpointRecord s = three_particles();
  damage(s);
  try {
    validate_state(s, kOrigin, layers);
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), "f.h5");
    return e.object();
  }
  return "";
}

TEST(ValidateState, AcceptsAValidState) {
  EXPECT_EQ(refused_object([](CheckpointRecord&) {}), "");
}

TEST(ValidateState, RefusesDamagedParticles) {
  EXPECT_EQ(refused_object([](auto& s) { s.id[2] = 10; }), "/checkpoint/id");
  EXPECT_EQ(refused_object([](auto& s) { s.id[0] = -1; }), "/checkpoint/id");
  EXPECT_EQ(refused_object([](auto& s) { s.layer[1] = 3; }), "/checkpoint/layer");
  EXPECT_EQ(refused_object([](auto& s) { s.layer[1] = -1; }), "/checkpoint/layer");
  EXPECT_EQ(refused_object([](auto&) {}, 2), "/checkpoint/layer");  // layer 2 of a 2-layer bar
  EXPECT_EQ(refused_object([](auto& s) { s.fixed[1] = 2; }), "/checkpoint/fixed");
  EXPECT_EQ(refused_object([](auto& s) { s.radius[1] = kNaN; }), "/checkpoint/radius");
  EXPECT_EQ(refused_object([](auto& s) { s.radius[1] = -1e-3; }), "/checkpoint/radius");
  EXPECT_EQ(refused_object([](auto& s) { s.radius[1] = 0.0; }), "/checkpoint/radius");
  EXPECT_EQ(refused_object([](auto& s) { s.mass[2] = kInf; }), "/checkpoint/mass");
  EXPECT_EQ(refused_object([](auto& s) { s.inertia[2] = 0.0; }), "/checkpoint/inertia");
  EXPECT_EQ(refused_object([](auto& s) { s.inv_mass[1] = kInf; }), "/checkpoint/inv_mass");
  EXPECT_EQ(refused_object([](auto& s) { s.inv_mass[1] = 0.0; }), "/checkpoint/inv_mass");
  EXPECT_EQ(refused_object([](auto& s) { s.inv_mass[0] = 1.0; }), "/checkpoint/inv_mass");
  EXPECT_EQ(refused_object([](auto& s) { s.inv_inertia[2] = kNaN; }), "/checkpoint/inv_inertia");
  EXPECT_EQ(refused_object([](auto& s) { s.position[4] = kNaN; }), "/checkpoint/position");
  EXPECT_EQ(refused_object([](auto& s) { s.velocity[8] = kInf; }), "/checkpoint/velocity");
  EXPECT_EQ(refused_object([](auto& s) { s.rotation[0] = -kInf; }), "/checkpoint/rotation");
}

TEST(ValidateState, RefusesDamagedContactEntries) {
  EXPECT_EQ(refused_object([](auto& s) { s.owner_id[0] = 99; }), "/checkpoint/owner_id");
  EXPECT_EQ(refused_object([](auto& s) { s.partner_id[1] = 99; }), "/checkpoint/partner_id");
  EXPECT_EQ(refused_object([](auto& s) { s.partner_id[0] = 10; }), "/checkpoint/partner_id");
  EXPECT_EQ(refused_object([](auto& s) { s.touching[0] = 7; }), "/checkpoint/touching");
  EXPECT_EQ(refused_object([](auto& s) { s.shift[5] = kNaN; }), "/checkpoint/shift");
  EXPECT_EQ(refused_object([](auto& s) { s.history[3] = kNaN; }), "/checkpoint/history");
  // Owner 10 again after owner 11: its entries are split.
  EXPECT_EQ(refused_object([](auto& s) {
              s.owner_id.push_back(10);
              s.partner_id.push_back(12);
              s.shift.insert(s.shift.end(), 3, 0.0);
              s.touching.push_back(0);
              s.history.insert(s.history.end(), 2, 0.0);
            }),
            "/checkpoint/owner_id");
}

TEST(ValidateCheckpointScalars, RefusesNegativeCountsAndBadTime) {
  CheckpointRecord s = three_particles();
  EXPECT_NO_THROW(validate_checkpoint_scalars(s, kOrigin));
  s.step = -1;
  EXPECT_THROW(validate_checkpoint_scalars(s, kOrigin), FileError);
  s = three_particles();
  s.samples_written = -3;
  EXPECT_THROW(validate_checkpoint_scalars(s, kOrigin), FileError);
  s = three_particles();
  s.time = kNaN;
  EXPECT_THROW(validate_checkpoint_scalars(s, kOrigin), FileError);
  s.time = -1.0;
  EXPECT_THROW(validate_checkpoint_scalars(s, kOrigin), FileError);
}

PackingFileRecord small_packing() {
  PackingFileRecord p;
  p.n_layers = 3;
  p.layer_spacing = 1.4e-3;
  p.box_lo = {0.0, 0.0, 0.0};
  p.box_hi = {4e-3, 4e-3, 4.2e-3};
  p.layer_z = {0.7e-3, 2.1e-3, 3.5e-3};
  p.state = three_particles();
  return p;
}

TEST(ValidatePackingGeometry, RefusesABadBar) {
  EXPECT_NO_THROW(validate_packing_geometry(small_packing(), "p.h5"));
  const std::vector<std::function<void(PackingFileRecord&)>> damages = {
      [](auto& p) { p.n_layers = 0; },
      [](auto& p) { p.layer_z.pop_back(); },
      [](auto& p) { p.layer_z[1] = p.layer_z[0]; },
      [](auto& p) { p.layer_z[2] = kNaN; },
      [](auto& p) { p.box_lo[1] = kNaN; },
      [](auto& p) { p.box_hi[2] = -1.0; },
      [](auto& p) { p.layer_spacing = 0.0; },
      [](auto& p) { p.state.id.clear(); },
  };
  for (std::size_t k = 0; k < damages.size(); ++k) {
    PackingFileRecord p = small_packing();
    damages[k](p);
    EXPECT_THROW(validate_packing_geometry(p, "p.h5"), FileError) << "damage " << k;
  }
}

// The frame of small_packing(), with the three particles of three_particles() placed on
// their layers (positions are 0.5 m there: far outside the box).
PlacementFrame small_frame(const PackingFileRecord& p, bool periodic_z = false) {
  PlacementFrame f{.layer_z = p.layer_z, .layer_spacing = p.layer_spacing};
  for (int d = 0; d < 3; ++d) {
    f.lo[d] = p.box_lo[d];
    f.hi[d] = p.box_hi[d];
  }
  f.periodic[2] = periodic_z;
  return f;
}

CheckpointRecord placed(const PackingFileRecord& p) {
  CheckpointRecord s = p.state;
  for (std::size_t k = 0; k < 3; ++k)
    s.position[3 * k] = s.position[3 * k + 1] = 1e-3, s.position[3 * k + 2] = p.layer_z[k];
  return s;
}

std::string placement_refusal(const CheckpointRecord& s, const PlacementFrame& f) {
  try {
    validate_placement(s, kOrigin, f);
  } catch (const FileError& e) {
    return e.object();
  }
  return "";
}

TEST(ValidatePlacement, RefusesParticlesFarOutsideTheBoxOrOffTheirLayer) {
  const PackingFileRecord p = small_packing();
  const PlacementFrame frame = small_frame(p);
  CheckpointRecord s = placed(p);
  EXPECT_EQ(placement_refusal(s, frame), "");
  s.position[3 * 1 + 2] += 0.5e-3;  // a wave's displacement is far smaller; still accepted
  EXPECT_EQ(placement_refusal(s, frame), "");
  s = placed(p);
  s.position[0] = -1e300;
  EXPECT_EQ(placement_refusal(s, frame), "/checkpoint/position");
  s = placed(p);
  s.position[3 * 2 + 1] = 9e-3;  // beyond hi + one box length along y
  EXPECT_EQ(placement_refusal(s, frame), "/checkpoint/position");
  s = placed(p);
  s.layer = {0, 0, 0};  // every label 0: the last particle is more than 2 spacings off
  s.position[3 * 2 + 2] = p.layer_z[2] + 0.2e-3;
  EXPECT_EQ(placement_refusal(s, frame), "/checkpoint/layer");
}

TEST(ValidatePlacement, MeasuresLayerDistancesAcrossAPeriodicBoundary) {
  PackingFileRecord p = small_packing();
  CheckpointRecord s = placed(p);
  s.position[2] = p.layer_z[0] - 0.3e-3 + 4.2e-3;  // layer 0's particle wrapped past the top
  EXPECT_EQ(placement_refusal(s, small_frame(p, false)), "/checkpoint/layer");
  EXPECT_EQ(placement_refusal(s, small_frame(p, true)), "");
}

TEST(FileErrorFrom, KeepsTheObjectOfAnHdf5Failure) {
  const FileError e =
      file_error_from("r.h5", std::runtime_error("r.h5:/checkpoint: failed to open dataset 'id'"));
  EXPECT_EQ(e.file(), "r.h5");
  EXPECT_EQ(e.object(), "/checkpoint");
  EXPECT_STREQ(e.what(), "r.h5:/checkpoint: failed to open dataset 'id'");
  const FileError plain = file_error_from("r.h5", std::runtime_error("something else"));
  EXPECT_STREQ(plain.what(), "r.h5: something else");
  EXPECT_THROW(read_or_refuse("r.h5", []() -> int { throw std::runtime_error("r.h5: failed"); }),
               FileError);
  EXPECT_THROW(read_or_refuse("r.h5", []() -> int { throw FileKindError("r.h5 is a ..."); }),
               FileKindError);
  EXPECT_EQ(read_or_refuse("r.h5", [] { return 7; }), 7);
}

TEST(PairIndices, MapsIdsToPositionsAndRefusesUnknownIds) {
  const std::vector<std::int64_t> ids{7, 3, 5};
  const std::vector<std::int64_t> pairs{3, 5, 7, 3};
  EXPECT_EQ(pair_indices(ids, pairs, {"r.h5", "/packing"}),
            (std::vector<std::int64_t>{1, 2, 0, 1}));
  try {
    pair_indices(ids, std::vector<std::int64_t>{3, 8}, {"r.h5", "/packing"});
    ADD_FAILURE() << "an unknown id was accepted";
  } catch (const FileError& e) {
    EXPECT_EQ(e.object(), "/packing/contacts/pairs");
    EXPECT_NE(std::string(e.what()).find("r.h5:/packing/contacts/pairs"), std::string::npos);
  }
  EXPECT_THROW(pair_indices(ids, std::vector<std::int64_t>{5, 5}, {"r.h5", "/packing"}), FileError);
  EXPECT_THROW(pair_indices(std::vector<std::int64_t>{1, 1}, std::vector<std::int64_t>{},
                            {"r.h5", "/packing"}),
               FileError);
}

}  // namespace
}  // namespace granwave
