#include "app/export_robomimic.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>

#include "app/export_feedback.h"
#include "core/atomic_file.h"
#include "sim/episode.h"

namespace scaffold::app {

namespace {

// ---- libhdf5, C API: handles closed on scope exit, every failure a HdfError -------------

struct HdfError {
  std::string what;
};

// The HDF5 error stack as one line: what the failed call says, then the innermost cause
// (each description up to its first line break).
herr_t collectError(unsigned n, const H5E_error2_t* e, void* out) {
  auto& s = *static_cast<std::pair<std::string, std::string>*>(out);
  std::string line = e->desc ? e->desc : "";
  line = line.substr(0, line.find('\n'));
  if (n == 0) s.first = line;
  s.second = line;
  return 0;
}

[[noreturn]] void fail(const std::string& doing) {
  std::pair<std::string, std::string> msg;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collectError, &msg);
  H5Eclear2(H5E_DEFAULT);
  std::string what = "cannot " + doing;
  if (!msg.first.empty()) what += " (" + msg.first + (msg.second != msg.first ? "; " + msg.second : "") + ")";
  throw HdfError{what};
}

class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t), const std::string& doing) : id_(id), close_(close) {
    if (id_ < 0) fail(doing);
  }
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
  operator hid_t() const { return id_; }
  // Closing a file writes what it buffers: its failure is a failed save.
  void close(const std::string& doing) {
    const herr_t r = close_(id_);
    id_ = -1;
    if (r < 0) fail(doing);
  }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t r, const std::string& doing) {
  if (r < 0) fail(doing);
}

// Group and dataset creation without modification times, so that a session exports to the
// same bytes every time.
struct Props {
  Id gcpl{H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "make a property list"};
  Id dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "make a property list"};
  Props() {
    check(H5Pset_obj_track_times(gcpl, false), "set a property");
    check(H5Pset_obj_track_times(dcpl, false), "set a property");
  }
};

Id group(hid_t loc, const std::string& name, const Props& p) {
  return Id(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, p.gcpl, H5P_DEFAULT), H5Gclose, "create group " + name);
}

Id utf8String() {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose, "make a string type");
  check(H5Tset_size(t, H5T_VARIABLE), "make a string type");
  check(H5Tset_cset(t, H5T_CSET_UTF8), "make a string type");
  return t;
}

void attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
          std::size_t count = 0) {  // count 0: a scalar; else a 1-D array of count values
  const hsize_t dims[1] = {static_cast<hsize_t>(count)};
  Id space(count ? H5Screate_simple(1, dims, nullptr) : H5Screate(H5S_SCALAR), H5Sclose, "make a dataspace");
  Id a(H5Acreate2(obj, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "create attribute " + name);
  check(H5Awrite(a, mem_type, value), "write attribute " + name);
}
void attr(hid_t obj, const std::string& name, const std::string& v) {
  const Id t = utf8String();
  const char* c = v.c_str();
  attr(obj, name, t, t, &c);
}
void attr(hid_t obj, const std::string& name, std::int64_t v) { attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v); }
void attr(hid_t obj, const std::string& name, std::uint64_t v) { attr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &v); }
void attr(hid_t obj, const std::string& name, double v) { attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v); }
void attr(hid_t obj, const std::string& name, const std::vector<std::int64_t>& v) {
  // An empty list is a zero-length array (h5py reads it as an empty array).
  const std::int64_t none = 0;
  const hsize_t dims[1] = {v.size()};
  Id space(H5Screate_simple(1, dims, nullptr), H5Sclose, "make a dataspace");
  Id a(H5Acreate2(obj, name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
       "create attribute " + name);
  check(H5Awrite(a, H5T_NATIVE_INT64, v.empty() ? &none : v.data()), "write attribute " + name);
}

// A rows x cols dataset (cols 0: 1-D) of row-major values.
template <class T>
void dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const std::vector<T>& v,
             std::size_t rows, std::size_t cols, const Props& p) {
  const hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
  Id space(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose, "make a dataspace");
  Id d(H5Dcreate2(loc, name.c_str(), file_type, space, H5P_DEFAULT, p.dcpl, H5P_DEFAULT), H5Dclose,
       "create dataset " + name);
  if (!v.empty()) check(H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "write dataset " + name);
}
void f64(hid_t loc, const std::string& name, const std::vector<double>& v, std::size_t rows, std::size_t cols,
         const Props& p) {
  dataset(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, rows, cols, p);
}
void i32(hid_t loc, const std::string& name, const std::vector<std::int32_t>& v, std::size_t rows, std::size_t cols,
         const Props& p) {
  dataset(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT32, v, rows, cols, p);
}
void i64(hid_t loc, const std::string& name, const std::vector<std::int64_t>& v, const Props& p) {
  dataset(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, v, v.size(), 0, p);
}

// robomimic's filter keys: a 1-D dataset of fixed-length byte strings (numpy dtype "S").
void stringList(hid_t loc, const std::string& name, const std::vector<std::string>& v, const Props& p) {
  std::size_t width = 1;
  for (const auto& s : v) width = std::max(width, s.size());
  Id t(H5Tcopy(H5T_C_S1), H5Tclose, "make a string type");
  check(H5Tset_size(t, width), "make a string type");
  check(H5Tset_strpad(t, H5T_STR_NULLPAD), "make a string type");
  std::vector<char> buf(v.size() * width, '\0');
  for (std::size_t i = 0; i < v.size(); ++i) std::copy(v[i].begin(), v[i].end(), buf.begin() + i * width);
  dataset(loc, name, t, t, buf, v.size(), 0, p);
}

// ---- the layout ---------------------------------------------------------------------------

// A name that HDF5 would take for a path (or that is no name) cannot be a group's name.
void checkName(const std::string& name, const std::string& what) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw HdfError{what + " \"" + name + "\" cannot name an HDF5 group"};
}

void writeDemo(hid_t data, const std::string& key, const core::RunRecord& r, const core::Learner& learner,
               const Props& p) {
  const std::size_t n = r.trace.size();
  const std::vector<StepFeedback> fb = stepFeedback(learner, r);
  std::vector<double> actions, features, pose, rewards(n, 0.0), corrected;
  std::vector<std::int64_t> dones(n, 0);
  std::vector<std::int32_t> mode, op, credit;
  for (std::size_t i = 0; i < n; ++i) {
    const core::TraceStep& st = r.trace[i];
    actions.insert(actions.end(), {st.a[0], st.a[1]});
    for (int k = 0; k < core::kObsDim; ++k) features.push_back(st.z[k]);
    pose.insert(pose.end(), {st.x, st.y, st.theta});
    mode.push_back(static_cast<std::int32_t>(st.mode));
    op.push_back(fb[i].op);
    credit.push_back(fb[i].credit ? 1 : 0);
    corrected.insert(corrected.end(), {fb[i].corrected[0], fb[i].corrected[1]});
  }
  if (n > 0) {
    dones[n - 1] = 1;
    // Reaching the finish line: a stretch's demonstration that got to its stretch's end did not.
    if (r.outcome == core::Outcome::Success && r.stretch_run < 0) rewards[n - 1] = 1.0;
  }
  Id g = group(data, key, p);
  attr(g, "num_samples", static_cast<std::int64_t>(n));
  attr(g, "run_id", static_cast<std::int64_t>(r.id));
  attr(g, "kind", core::runKindName(r.kind));
  attr(g, "course", r.course.name());
  attr(g, "policy", r.policy);
  attr(g, "outcome", core::outcomeName(r.outcome));
  attr(g, "seed", static_cast<std::uint64_t>(r.seed));
  attr(g, "phase", static_cast<std::int64_t>(r.phase));
  attr(g, "completion", r.completion);
  attr(g, "stretch_run", static_cast<std::int64_t>(r.stretch_run));  // -1: not a stretch's demonstration
  attr(g, "stretch_step", static_cast<std::int64_t>(r.stretch_step));
  f64(g, "actions", actions, n, 2, p);
  {
    Id obs = group(g, "obs", p);
    f64(obs, "features", features, n, core::kObsDim, p);
    f64(obs, "pose", pose, n, 3, p);
    Id pd(H5Dopen2(obs, "pose", H5P_DEFAULT), H5Dclose, "open dataset pose");
    attr(pd, "analysis_only", static_cast<std::int64_t>(1));
    attr(pd, "description",
         std::string("x, y (m), theta (rad) in the world frame: where the simulator put the robot, which the robot "
                     "does not observe; for analysis, not an observation to learn from"));
  }
  f64(g, "rewards", rewards, n, 0, p);
  i64(g, "dones", dones, p);
  i32(g, "action_mode", mode, n, 0, p);
  i32(g, "feedback_operator", op, n, 0, p);
  i32(g, "credit", credit, n, 0, p);
  f64(g, "actions_corrected", corrected, n, 2, p);
}

void writeLearnerData(hid_t file, const core::Session& s, const Props& p) {
  Id all = group(file, "datasets", p);
  // Selection's metric (which dataset the scaffolded policy predicts from), as each dataset's own.
  attr(all, "selection_inv_bandwidth", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.selection.s.data(), core::kObsDim);
  for (std::size_t j = 0; j < s.datasets.size(); ++j) {
    const core::Dataset& d = s.datasets[j];
    checkName(d.name, "dataset");
    std::vector<double> obs, act;
    std::vector<std::int32_t> origin;
    for (const core::DataPoint& pt : d.points) {
      for (int k = 0; k < core::kObsDim; ++k) obs.push_back(pt.z[k]);
      act.insert(act.end(), {pt.a[0], pt.a[1]});
      origin.insert(origin.end(), {static_cast<std::int32_t>(pt.origin.kind), pt.origin.op, pt.origin.param,
                                   pt.origin.run});
    }
    Id g = group(all, d.name, p);
    attr(g, "index", static_cast<std::int64_t>(j));
    if (j < s.bandwidths.size()) {
      const core::InvBandwidth& b = s.bandwidths[j].s;
      attr(g, "inv_bandwidth", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, b.data(), core::kObsDim);
    }
    f64(g, "obs", obs, d.size(), core::kObsDim, p);
    f64(g, "actions", act, d.size(), 2, p);
    i32(g, "origin", origin, d.size(), 4, p);
  }
}

// The demo keys by kind: whole demonstrations (from a course's start), demonstrations of a
// stretch of another run (take-overs, the baseline's answers), practice runs.
struct KindMasks {
  std::vector<std::string> demonstrations, stretches, practice;
};

void writeMasks(hid_t file, const std::map<core::CourseId, std::vector<std::string>>& by_course, const KindMasks& kinds,
                const Props& p) {
  Id mask = group(file, "mask", p);
  for (const auto& [course, keys] : by_course) {
    checkName(course.name(), "course");
    if (course.name() == "demonstrations" || course.name() == "stretches" || course.name() == "practice")
      throw HdfError{"a region named \"" + course.name() + "\" would clash with mask/" + course.name()};
    stringList(mask, course.name(), keys, p);
  }
  stringList(mask, "demonstrations", kinds.demonstrations, p);
  stringList(mask, "stretches", kinds.stretches, p);
  stringList(mask, "practice", kinds.practice, p);
}

// The file is built in memory (HDF5's core driver, no backing store) and handed over as its
// image: the atomic save then writes, checks and fsyncs it like any other file. libhdf5 1.10
// does not survive a failed write to disk well (after a full disk's failed H5Fclose it
// crashes at exit), and a file in memory cannot fail that way.
RobomimicSummary buildImage(const core::Session& s, std::vector<char>& image) {
  Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "make a property list");
  check(H5Pset_fapl_core(fapl, std::size_t(1) << 20, false), "use HDF5's in-memory driver");
  Id file(H5Fcreate("scaffold-export.hdf5", H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose, "create the HDF5 file");
  RobomimicSummary sum;
  {
    const Props p;
    const core::Learner learner(s.primitives, s.config);  // operator amounts and limits only
    std::map<core::CourseId, std::vector<std::string>> by_course;
    KindMasks kinds;
    {
      Id data = group(file, "data", p);
      for (const core::RunRecord& r : s.history) {
        if (!r.full_trace) {
          sum.left_out.push_back(r.id);
          continue;
        }
        const std::string key = "demo_" + std::to_string(sum.demos++);
        writeDemo(data, key, r, learner, p);
        sum.steps += r.trace.size();
        by_course[r.course].push_back(key);
        (r.kind != core::RunKind::Demo ? kinds.practice
         : r.stretch_run >= 0          ? kinds.stretches
                                       : kinds.demonstrations)
            .push_back(key);
      }
      attr(data, "total", static_cast<std::int64_t>(sum.steps));
      attr(data, "env_args", robomimicEnvArgs(s));
      attr(data, "runs_without_full_trace", std::vector<std::int64_t>(sum.left_out.begin(), sum.left_out.end()));
      attr(data, "scaffold_format", std::string("scaffold-robomimic"));
      attr(data, "scaffold_format_version", static_cast<std::int64_t>(2));
    }
    writeMasks(file, by_course, kinds, p);
    writeLearnerData(file, s, p);
  }
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "write the HDF5 file");
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  if (size < 0) fail("take the HDF5 file's image");
  image.resize(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file, image.data(), image.size()) != size) fail("take the HDF5 file's image");
  file.close("close the HDF5 file");
  return sum;
}

}  // namespace

std::string robomimicEnvArgs(const core::Session& s) {
  const sim::EpisodeConfig e;  // every run of a session is made with these (Arena's default)
  const sim::CameraConfig& c = e.camera;
  const nlohmann::json kwargs = {
      {"track_file", s.track_file},
      {"track", s.track},
      {"primitives", s.primitives},
      {"phase", s.phase},
      {"learner", core::settingsJson(s.config, s.keep_full_traces)},
      {"camera",
       {{"width", c.width}, {"height", c.height}, {"fov_deg", c.fov_deg}, {"range", c.range},
        {"mount_height", c.mount_height}, {"pitch_deg", c.pitch_deg}, {"noise_sd", c.noise_sd},
        {"border_spacing", c.border_spacing}}},
      {"world",
       {{"dt", e.world.dt}, {"noise_v_sd", e.world.noise_v_sd}, {"noise_omega_sd", e.world.noise_omega_sd}}},
      {"features",
       {{"history_frames", e.features.history_frames}, {"min_points", e.features.min_points},
        {"ridge", e.features.ridge}}},
      {"episode",
       {{"max_time", e.max_time}, {"stop_speed", e.stop_speed}, {"stop_time", e.stop_time},
        {"start_grace", e.start_grace}, {"start_lateral", e.start_lateral},
        {"start_heading_deg", e.start_heading_deg}}}};
  return nlohmann::json{{"env_name", "scaffold"}, {"env_kwargs", kwargs}}.dump();
}

RobomimicSummary writeRobomimic(const std::string& path, const core::Session& s) {
  // Messages go into the WriteError, not to stderr.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  core::AtomicFile out(path);  // refuses what is not a regular file before any work
  RobomimicSummary sum;
  std::vector<char> image;
  try {
    sum = buildImage(s, image);
  } catch (const HdfError& e) {
    throw core::WriteError(path + ": " + e.what + " (nothing was replaced)");
  } catch (const std::invalid_argument& e) {  // a feedback item outside its trace
    throw core::WriteError(path + ": " + e.what() + " (nothing was replaced)");
  }
  out.write(std::string_view(image.data(), image.size()));
  out.commit();  // fsync, then the checked rename
  return sum;
}

}  // namespace scaffold::app
