#include "fprm/bridges/ompl/planner_registry.hpp"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <algorithm>
#include <functional>
#include <stdexcept>

namespace fprm::ompl_bridge {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Allocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
Allocator allocator() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

// Not BITstar (nor ABIT*, AIT*): they sample through an informed sampler, which OMPL 1.5 has only
// for RealVector, SE2 and SE3 spaces ("PathLengthDirectInfSampler only supports ...").
const std::vector<std::pair<std::string, Allocator>>& registry() {
  static const std::vector<std::pair<std::string, Allocator>> planners = {
      {"RRTConnect", allocator<og::RRTConnect>()},
      {"RRT", allocator<og::RRT>()},
      {"BiTRRT", allocator<og::BiTRRT>()},
      {"RRTstar", allocator<og::RRTstar>()},
      {"KPIECE1", allocator<og::KPIECE1>()},
      {"BKPIECE1", allocator<og::BKPIECE1>()},
      {"LBKPIECE1", allocator<og::LBKPIECE1>()},
      {"PRM", allocator<og::PRM>()},
      {"LazyPRM", allocator<og::LazyPRM>()},
      {"PRMstar", allocator<og::PRMstar>()},
      {"LazyPRMstar", allocator<og::LazyPRMstar>()},
      {"EST", allocator<og::EST>()},
      {"BiEST", allocator<og::BiEST>()},
      {"SBL", allocator<og::SBL>()},
  };
  return planners;
}

}  // namespace

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, allocate] : registry()) out.push_back(name);
    return out;
  }();
  return names;
}

bool is_planner_name(std::string_view name) {
  const auto& names = planner_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  for (const auto& [known, allocate] : registry())
    if (known == name) return allocate(si);
  throw std::invalid_argument("unknown OMPL planner " + name);
}

}  // namespace fprm::ompl_bridge
