// The Cluster calls for one process: motbench built without MPI (cluster_mpi.cpp is the same
// calls on MPI).
#ifndef MOTBENCH_WITH_MPI

#include <cstdio>
#include <cstdlib>

#include "optim/distributed/cluster.hpp"

namespace motbench {

const Cluster& Cluster::world() {
  static const Cluster single;
  return single;
}

std::vector<std::string> Cluster::all_gather(std::string_view mine) const {
  return {std::string(mine)};
}

std::string Cluster::broadcast(std::string text) const {
  return text;
}

double Cluster::broadcast(double value) const {
  return value;
}

const Cluster& Cluster::split(int /*groups*/) const {
  return *this;
}

ClusterSession::ClusterSession(int& /*argc*/, char**& /*argv*/) {}

ClusterSession::~ClusterSession() = default;

void ClusterSession::abort_job(int code, const std::string& line) const {
  std::fputs((line + "\n").c_str(), stderr);
  std::exit(code);
}

}  // namespace motbench

#endif
