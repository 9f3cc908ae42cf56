#pragma once
// The names of every enum of src/model/params.hpp, as the scenario keys, TOML, JSON and the
// command line spell them (src/core/enum_names.hpp).
#include "src/core/enum_names.hpp"
#include "src/model/params.hpp"

namespace ftaudit::sim {

constexpr EnumName<Example> kExamples[] = {{"numerical", Example::numerical},
                                           {"robot-arm", Example::robot_arm, "robot_arm"},
                                           {"chain", Example::chain},
                                           {"motor-arm", Example::motor_arm, "motor_arm"}};
constexpr EnumName<Design> kDesigns[] = {{"fixed-time", Design::fixed_time},
                                         {"finite-time", Design::finite_time},
                                         {"rbfnn", Design::rbfnn},
                                         {"fts", Design::fts},
                                         {"fteso", Design::fteso}};
constexpr EnumName<ObserverForm> kObserverForms[] = {{"literal", ObserverForm::literal},
                                                     {"implementable", ObserverForm::implementable}};
constexpr EnumName<TriggerMode> kTriggerModes[] = {
    {"aetm", TriggerMode::aetm}, {"fixed", TriggerMode::fixed}, {"ttm", TriggerMode::ttm}};
constexpr EnumName<Monitor> kMonitors[] = {{"continuous", Monitor::continuous},
                                           {"sampled", Monitor::sampled},
                                           {"fixed-step", Monitor::fixed_step, "fixed_step"}};
constexpr EnumName<FixedStepMethod> kIntegrators[] = {{"euler", FixedStepMethod::euler}, {"rk4", FixedStepMethod::rk4}};
constexpr EnumName<Lmm> kLmms[] = {{"auto", Lmm::automatic}, {"adams", Lmm::adams}, {"bdf", Lmm::bdf}};
constexpr EnumName<Solver> kSolvers[] = {{"cvode", Solver::cvode}, {"erk", Solver::erk}, {"dopri5", Solver::dopri5}};
constexpr EnumName<ObserverSolver> kObserverSolvers[] = {{"cvode", ObserverSolver::cvode},
                                                         {"radau5", ObserverSolver::radau5}};
constexpr EnumName<TrigMath> kTrigMaths[] = {{"libm", TrigMath::libm}, {"libmvec", TrigMath::libmvec}};

}  // namespace ftaudit::sim
