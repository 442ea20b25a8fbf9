// The model of a robot file at a slice orientation. Out of line: the constructor and the
// destructors of its vectors are compiled once, not in each file that builds a model.
#include "catena/robots/model.hpp"

#include <stdexcept>

namespace catena {

CdprModel::CdprModel(const Robot& robot, const Eigen::Vector3d& rpy) {
  if (robot.n() < 6) throw std::invalid_argument("a CDPR model needs at least 6 cables");
  name = robot.name;
  R = rotation_rpy(rpy);
  mass = robot.mass;
  g = robot.g;
  com = robot.com;
  for (int i = 0; i < robot.n(); ++i) {
    A.push_back(robot.A[i]);
    b.push_back(robot.b[i]);
    r.push_back(R * robot.b[i]);
    const Cable& c = robot.cables[i];
    cable.push_back({c.ideal, c.ideal ? 0.0 : c.EA0(), c.ideal ? 0.0 : c.w(robot.g)});
  }
  f_ext = Eigen::Vector3d(0.0, 0.0, -mass * g);
  m_ext = (R * com).cross(f_ext);
}

}  // namespace catena
