#pragma once
// Internal: the planner run behind both adapters' SolvePath functions.

#include <memory>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

namespace cspace::ompl_adapter::detail {

// Runs `planner` (built on si) from start to goal for up to `seconds`,
// minimising path length; the solution's states as `read` makes them
// (simplified first when `simplify`), or none without an exact solution.
template <class Read>
auto SolveStates(const ::ompl::base::SpaceInformationPtr& si,
                 const ::ompl::base::PlannerPtr& planner, const ::ompl::base::State* start,
                 const ::ompl::base::State* goal, double seconds, bool simplify, Read&& read) {
  namespace ob = ::ompl::base;
  std::vector<decltype(read(start))> out;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  planner->setProblemDefinition(pdef);
  planner->setup();
  if (planner->solve(seconds) != ob::PlannerStatus::EXACT_SOLUTION) return out;
  auto& path = *pdef->getSolutionPath()->as<::ompl::geometric::PathGeometric>();
  if (simplify) ::ompl::geometric::PathSimplifier(si).simplifyMax(path);
  for (const ob::State* state : path.getStates()) out.push_back(read(state));
  return out;
}

}  // namespace cspace::ompl_adapter::detail
