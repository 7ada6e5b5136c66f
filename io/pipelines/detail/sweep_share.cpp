#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/pipelines/detail/sweep_share.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>

namespace pkmfe::detail {

std::set<int> poses_not_of_rank(int n, const std::set<int>& earlier, int max_poses, int rank,
                                int count) {
  std::set<int> skip;
  int k = 0;  // position of the pose among those to compute
  for (int i = 0; i < n; ++i) {
    if (earlier.count(i)) {
      skip.insert(i);
      continue;
    }
    const bool in_run = max_poses <= 0 || k < max_poses;
    if (!in_run || k % count != rank) skip.insert(i);
    ++k;
  }
  return skip;
}

std::vector<std::uint8_t> pack_start(const SweepStart& s) {
  return nlohmann::json::to_msgpack({{"ok", s.ok}, {"check", s.check}, {"earlier", s.earlier}});
}

SweepStart unpack_start(const std::vector<std::uint8_t>& bytes) {
  const nlohmann::json j = nlohmann::json::from_msgpack(bytes);
  SweepStart s;
  s.ok = j.at("ok").get<bool>();
  s.check = j.at("check").get<std::string>();
  s.earlier = j.at("earlier").get<std::vector<int>>();
  return s;
}

namespace {

nlohmann::json point_json(const SweepPoint& p) {
  std::vector<double> f(p.frequencies_hz.data(), p.frequencies_hz.data() + p.frequencies_hz.size());
  std::vector<double> k;
  for (const KinematicMeasureField& m : kinematic_measure_fields())
    k.push_back(p.kinematics.*m.value);
  return {{"i", p.index},
          {"r", p.reachable},
          {"why", p.reason},
          {"s", static_cast<int>(p.status)},
          {"m", p.message},
          {"sg", p.singular},
          {"f", f},
          {"kmin", p.kmin},
          {"k", k},
          {"ks",
           {p.kinematics.direct_singular, p.kinematics.inverse_singular,
            p.kinematics.constraint_singular}}};
}

SweepPoint json_point(const nlohmann::json& j, const SweepGrid& grid) {
  SweepPoint p;
  p.index = j.at("i").get<int>();
  if (p.index < 0 || p.index >= grid.size())
    throw InputError("sweep share: index " + std::to_string(p.index) + " outside the grid");
  p.pose = grid.pose(p.index);
  p.rotation_z = grid.rotation_z(p.index);
  p.reachable = j.at("r").get<bool>();
  p.reason = j.at("why").get<std::string>();
  p.status = static_cast<Status>(j.at("s").get<int>());
  p.message = j.at("m").get<std::string>();
  p.singular = j.at("sg").get<bool>();
  const auto f = j.at("f").get<std::vector<double>>();
  p.frequencies_hz = Eigen::Map<const VecX>(f.data(), static_cast<Eigen::Index>(f.size()));
  p.kmin = j.at("kmin").get<double>();
  const auto k = j.at("k").get<std::vector<double>>();
  const auto& fields = kinematic_measure_fields();
  if (k.size() != fields.size()) throw InputError("sweep share: bad kinematic measures");
  for (std::size_t m = 0; m < k.size(); ++m) p.kinematics.*fields[m].value = k[m];
  const auto ks = j.at("ks").get<std::vector<bool>>();
  if (ks.size() != 3) throw InputError("sweep share: bad kinematic flags");
  p.kinematics.direct_singular = ks[0];
  p.kinematics.inverse_singular = ks[1];
  p.kinematics.constraint_singular = ks[2];
  return p;
}

}  // namespace

std::vector<std::uint8_t> pack_share(const SweepShare& s) {
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPoint& p : s.points) points.push_back(point_json(p));
  return nlohmann::json::to_msgpack({{"rc", s.exit_code},
                                     {"error", s.error},
                                     {"threads", s.threads},
                                     {"built", s.systems_built},
                                     {"rebuilds", s.rebuilds},
                                     {"points", points}});
}

SweepShare unpack_share(const std::vector<std::uint8_t>& bytes, const SweepGrid& grid) {
  const nlohmann::json j = nlohmann::json::from_msgpack(bytes);
  SweepShare s;
  s.exit_code = j.at("rc").get<int>();
  s.error = j.at("error").get<std::string>();
  s.threads = j.at("threads").get<int>();
  s.systems_built = j.at("built").get<int>();
  s.rebuilds = j.at("rebuilds").get<int>();
  for (const auto& p : j.at("points")) s.points.push_back(json_point(p, grid));
  return s;
}

}  // namespace pkmfe::detail
