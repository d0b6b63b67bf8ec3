// Racetrack geometry (docs/track-format.md). World frame: x east, y north, metres; headings
// in radians counter-clockwise from +x. The centreline is a chain of straights and arcs
// (positive arc angle: left turn). Arc length s runs along it from 0 at its first point to
// length() at its end; the start and finish lines cross it at s = start_s and s = finish_s.
// The track continues as a straight run-in before s = 0 and a run-out after the end so that
// the camera sees borders there too; both are closed by end caps.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace scaffold::sim {

// Radians per degree: track files and the camera's configuration give angles in degrees.
inline constexpr double kDeg = std::numbers::pi / 180.0;

struct Pose {
  double x = 0, y = 0, theta = 0;
};

struct Vec2 {
  double x = 0, y = 0;
};

struct Segment {
  enum Type { Straight, Arc } type = Straight;
  double length = 0;     // straights: metres
  double radius = 0;     // arcs: metres
  double angle = 0;      // arcs: radians, + left (ccw), - right
  double arcLength() const;
};

struct Region {
  double from = 0, to = 0;  // arc length, metres
};

struct TrackSample {
  Vec2 p;          // centreline point
  double heading;  // tangent direction
  double s;        // arc length (negative in the run-in)
  double curvature;  // 1/m, + left
};

// Sampling of the centreline and borders, built once per track.
struct TrackConfig {
  double sample_spacing = 0.05;  // m, centreline/border sampling
  double run_in = 3.0;           // m of straight before s = 0
  double run_out = 6.0;          // m of straight after the end
};

class Track {
 public:
  // Throws std::runtime_error "SOURCE: /pointer: problem" on invalid input; `pointer_prefix`
  // is where the track sits in SOURCE ("/track" for the track a session embeds).
  static Track fromJson(const nlohmann::json& j, const std::string& source, const TrackConfig& cfg = {},
                        const std::string& pointer_prefix = "");
  // At most 64 MiB, 10,000 entries in any array or object, 200,000 values: checked while the
  // file streams in (core/json_stream.h), so an oversized file is refused early.
  static Track load(const std::string& path, const TrackConfig& cfg = {});
  static constexpr std::size_t kMaxFileBytes = 64u << 20, kMaxElements = 10'000, kMaxValues = 200'000;

  const std::string& name() const { return name_; }
  const nlohmann::json& json() const { return json_; }
  double width() const { return width_; }
  double robotRadius() const { return robot_radius_; }
  // Half the width the robot's centre may use: width/2 - robot radius.
  double freeHalfWidth() const { return width_ / 2 - robot_radius_; }
  double length() const { return length_; }
  double startS() const { return start_s_; }
  double finishS() const { return finish_s_; }
  const std::map<std::string, Region>& regions() const { return regions_; }
  const Region* region(const std::string& name) const;
  const std::vector<Segment>& segments() const { return segments_; }

  // Samples including run-in and run-out, ordered by s.
  const std::vector<TrackSample>& samples() const { return samples_; }
  // 1/m: the largest |curvature| of the centreline (the sharpest turn's 1 / radius).
  double maxCurvature() const;
  // Visible borders (at width/2) and the shrunk collision borders (at freeHalfWidth()).
  const std::vector<Vec2>& leftBorder() const { return left_; }
  const std::vector<Vec2>& rightBorder() const { return right_; }
  const std::vector<Vec2>& leftCollision() const { return left_c_; }
  const std::vector<Vec2>& rightCollision() const { return right_c_; }

  Pose poseAt(double s) const;  // on the centreline, heading along it
  // Line across the track at s, between the two visible borders.
  std::pair<Vec2, Vec2> lineAt(double s) const;

  struct Projection {
    double s = 0;        // arc length of the nearest centreline point
    double lateral = 0;  // signed offset, + left of the centreline
    std::size_t index = 0;
  };
  // Nearest centreline point. With hint, searches only samples within `window` metres of
  // arc length around it (so that a course passing near itself cannot make progress jump).
  Projection project(double x, double y, const Projection* hint = nullptr, double window = 2.0) const;

 private:
  std::string name_;
  nlohmann::json json_;
  double width_ = 1.5, robot_radius_ = 0.3, length_ = 0, start_s_ = 0, finish_s_ = 0;
  std::vector<Segment> segments_;
  std::map<std::string, Region> regions_;
  std::vector<TrackSample> samples_;
  std::vector<Vec2> left_, right_, left_c_, right_c_;
  double spacing_ = 0.05;
};

}  // namespace scaffold::sim
