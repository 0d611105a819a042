#include "sim/motion.h"

#include <cmath>

#include "sim/random.h"

namespace vkp::sim {

namespace {

using Eigen::Vector2d;

double yaw_of(const Vector2d& d) { return std::atan2(d.y(), d.x()); }

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

Vector2d random_point(const Layout& l, std::mt19937_64& g) {
  return {uniform(g, l.walk_min.x(), l.walk_max.x()), uniform(g, l.walk_min.y(), l.walk_max.y())};
}

// A heading at a stop: facing the camera, turned away or sideways, a little off exactly.
double stop_heading(const Layout& l, const Vector2d& at, std::mt19937_64& g) {
  const double towards = yaw_of(l.camera - at);
  const double turns[4] = {0, M_PI, M_PI / 2, -M_PI / 2};
  return towards + turns[uniform_int(g, 0, 3)] + uniform(g, -0.3, 0.3);
}

Action walk(const Vector2d& to) { return {Action::Kind::kWalk, to, 0, 0, Activity::kStand}; }

Action stand(double duration, double heading, Activity a) {
  return {Action::Kind::kStand, Vector2d::Zero(), duration, heading, a};
}

// What a stopped person does with the arms; one holding a box keeps holding it (and draws
// nothing).
Activity stop_activity(const Habits& h, bool carrying, std::mt19937_64& g) {
  if (carrying) return Activity::kStand;
  const double x = uniform01(g);
  if (x < h.arms_out_probability) return Activity::kArmsOut;
  if (x < h.arms_out_probability + h.phone_probability) return Activity::kPhone;
  if (x < h.arms_out_probability + h.phone_probability + h.wave_probability) return Activity::kWave;
  return Activity::kStand;
}

// One walking cycle (two steps) is about 0.83 of a person's height.
double cycle_length(const PersonPlan& p) { return 0.83 * p.body.height; }

}  // namespace

std::optional<BodyState> state_at(const PersonPlan& plan, double t) {
  double local = t - plan.start_time;
  if (local < 0) return std::nullopt;
  Vector2d pos = plan.start;
  double heading = 0, travelled = 0;
  BodyState s;
  s.carrying = plan.carrying;
  s.bag = plan.bag;
  for (const Action& a : plan.actions) {
    if (a.kind == Action::Kind::kWalk) {
      const Vector2d step = a.target - pos;
      const double dist = step.norm();
      if (dist > 1e-9) heading = yaw_of(step);
      const double duration = dist / plan.speed;
      if (local < duration) {
        const double done = local * plan.speed;
        s.position = pos + step * (done / dist);
        s.heading = heading;
        s.activity = Activity::kWalk;
        s.phase = 2 * M_PI * (travelled + done) / cycle_length(plan);
        return s;
      }
      local -= duration;
      travelled += dist;
      pos = a.target;
      continue;
    }
    if (local < a.duration) {
      s.position = a.kind == Action::Kind::kSit ? a.target : pos;
      s.heading = a.heading;
      s.activity = a.kind == Action::Kind::kSit ? Activity::kSit : a.activity;
      if (s.activity != Activity::kStand) s.carrying = false;
      if (s.activity != Activity::kStand && s.activity != Activity::kArmsOut) s.bag = false;
      return s;
    }
    local -= a.duration;
    heading = a.heading;
  }
  return std::nullopt;
}

PersonPlan plan_wanderer(int id, const Layout& l, const Habits& h, const Vector2d& start, double t0,
                         std::mt19937_64& g) {
  PersonPlan p;
  p.id = id;
  p.body = random_body(g);
  p.start_time = t0;
  p.start = start;
  p.speed = uniform(g, 0.9, 1.5);
  p.carrying = chance(g, h.carry_probability);
  std::mt19937_64 side = make_rng(p.body.texture_seed, 1, Stream::kPeople);  // draws nothing from g
  p.bag = !p.carrying && chance(side, h.bag_probability);
  const bool sits = !l.seats.empty() && chance(g, h.sit_probability);
  const int n = uniform_int(g, h.waypoints_min, h.waypoints_max);
  const int sit_after = sits ? uniform_int(g, 0, n - 1) : -1;
  for (int i = 0; i < n; ++i) {
    const Vector2d to = random_point(l, g);
    p.actions.push_back(walk(to));
    if (chance(g, h.stop_probability))
      p.actions.push_back(stand(uniform(g, 1.5, 5.0), stop_heading(l, to, g), stop_activity(h, p.carrying, g)));
    if (i == sit_after) {
      const Seat& seat = l.seats[uniform_int(g, 0, static_cast<int>(l.seats.size()) - 1)];
      const Vector2d front = seat.hips + 0.5 * Vector2d(std::cos(seat.heading), std::sin(seat.heading));
      p.actions.push_back(walk(front));
      p.actions.push_back({Action::Kind::kSit, seat.hips, uniform(g, 4.0, 12.0), seat.heading, Activity::kSit});
      p.carrying = false;  // hands on the lap: no box for a sitter
    }
  }
  p.actions.push_back(walk(l.entries[uniform_int(g, 0, static_cast<int>(l.entries.size()) - 1)]));
  return p;
}

PersonPlan plan_pass_by(int id, const Layout& l, double near, double far, double t0, std::mt19937_64& g) {
  PersonPlan p;
  p.id = id;
  p.body = random_body(g);
  p.start_time = t0;
  p.speed = uniform(g, 0.9, 1.5);
  p.bag = chance(g, 0.2);
  const Vector2d forward(std::cos(l.camera_yaw), std::sin(l.camera_yaw)), left(-forward.y(), forward.x());
  const double along = uniform(g, near, far), edge = along * std::tan(l.half_fov), outside = edge + 0.7;
  const double side = chance(g, 0.5) ? 1 : -1;
  const Vector2d centre = l.camera + along * forward;
  p.start = centre + side * outside * left;
  if (chance(g, 0.4)) {  // stops with the body across the image's edge, then turns back
    const Vector2d at = centre + side * edge * uniform(g, 0.85, 1.1) * left;
    p.actions = {walk(at), stand(uniform(g, 1.5, 4.0), stop_heading(l, at, g), stop_activity(Habits{}, false, g)),
                 walk(p.start)};
  } else {
    p.actions = {walk(centre - side * outside * left)};
  }
  return p;
}

std::vector<PersonPlan> plan_meeting(int first_id, const Layout& l, double t0, std::mt19937_64& g) {
  const Vector2d centre = random_point(l, g);
  const double a = uniform(g, 0, 2 * M_PI);
  const Vector2d u(std::cos(a), std::sin(a));
  const double talk = uniform(g, 3.0, 8.0);
  std::vector<PersonPlan> out;
  double arrive_first = 0;
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? -1 : 1;
    PersonPlan p;
    p.id = first_id + k;
    p.body = random_body(g);
    p.speed = uniform(g, 0.9, 1.4);
    p.start = l.entries[uniform_int(g, 0, static_cast<int>(l.entries.size()) - 1)];
    const Vector2d spot = centre + side * 0.45 * u;
    const double arrive = (spot - p.start).norm() / p.speed;
    if (k == 0) arrive_first = arrive;
    p.start_time = t0 + arrive_first - arrive;  // both arrive at once
    p.actions = {walk(spot), stand(talk, yaw_of(-side * u), Activity::kStand),
                 walk(l.entries[uniform_int(g, 0, static_cast<int>(l.entries.size()) - 1)])};
    out.push_back(p);
  }
  return out;
}

double facing_deg(const BodyState& s, const Vector2d& camera) {
  return std::abs(wrap(s.heading - yaw_of(camera - s.position))) * 180.0 / M_PI;
}

std::string pose_name(const BodyState& s, const Vector2d& camera) {
  switch (s.activity) {
    case Activity::kSit: return "sitting";
    case Activity::kArmsOut: return "arms_out";
    case Activity::kPhone: return "phone";
    case Activity::kWave: return "waving";
    case Activity::kWalk: return s.carrying ? "carrying" : "walking";
    case Activity::kStand: break;
  }
  if (s.carrying) return "carrying";
  const double off = std::abs(wrap(s.heading - yaw_of(camera - s.position)));
  if (off < M_PI / 4) return "front";
  if (off > 3 * M_PI / 4) return "back";
  return "side";
}

}  // namespace vkp::sim
