// One PETSc/SLEPc session for the whole test program (PETSc may be initialised only once).
#include <gtest/gtest.h>

#include <memory>

#include "granwave/eigen/petsc_system.hpp"

namespace {

class PetscEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { session_ = std::make_unique<granwave::PetscSession>(); }
  void TearDown() override { session_.reset(); }

 private:
  std::unique_ptr<granwave::PetscSession> session_;
};

[[maybe_unused]] ::testing::Environment* const kPetsc =
    ::testing::AddGlobalTestEnvironment(new PetscEnvironment);

}  // namespace
