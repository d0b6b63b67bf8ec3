#include "ui/evaluate_view.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QThread>
#include <QValueAxis>
#include <QVBoxLayout>
#include <optional>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "ui/background_task.h"
#include "ui/chart_axis.h"
#include "ui/save_dialog.h"
#include "ui/wording.h"

namespace scaffold::ui {

namespace {
const QColor kMeanSpeedColour(32, 159, 223), kMaxSpeedColour(153, 202, 83);  // the charts' theme's first two
constexpr int kChartMinWidthPx = 260;

QChartView* makeChart(const QString& title, QWidget* parent) {
  auto* chart = new QChart();
  chart->setTitle(title);
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->setMargins(QMargins(4, 4, 4, 4));
  auto* v = new QChartView(chart, parent);
  v->setRenderHint(QPainter::Antialiasing);
  // Below this the title, legend and axes leave no plot; the dock scrolls instead (the value
  // axis thins its ticks to the plot's height, chart_axis.h).
  v->setMinimumSize(kChartMinWidthPx, 150);
  return v;
}

QString pm(double m, double s, int prec) { return QString("%1 ± %2").arg(m, 0, 'f', prec).arg(s, 0, 'f', prec); }
}  // namespace

EvaluateView::EvaluateView(QWidget* parent) : QWidget(parent) {
  auto* top = new QHBoxLayout;
  target_ = new QComboBox(this);
  target_->setObjectName("EvaluateTarget");
  target_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  target_->setMinimumContentsLength(16);
  runs_ = new QSpinBox(this);
  runs_->setRange(1, 10000);
  runs_->setValue(20);
  runs_->setPrefix(tr("N = "));
  seed_ = new QSpinBox(this);
  seed_->setRange(0, 1'000'000);
  seed_->setValue(1);
  seed_->setPrefix(tr("seed "));
  run_ = new QPushButton(tr("Evaluate"), this);
  stop_ = new QPushButton(tr("Cancel"), this);
  stop_->setEnabled(false);
  auto* other = new QPushButton(tr("Other track..."), this);
  auto* clear = new QPushButton(tr("Clear"), this);
  save_ = new QPushButton(tr("Save results..."), this);
  save_->setObjectName("SaveEvaluations");
  save_->setToolTip(tr("The table as CSV: the results are not saved with the session"));
  top->addWidget(target_, 1);
  top->addWidget(other);
  top->addWidget(runs_);
  top->addWidget(seed_);
  top->addWidget(run_);
  top->addWidget(stop_);
  top->addWidget(clear);
  top->addWidget(save_);
  progress_ = new QProgressBar(this);
  top->addWidget(progress_);
  table_ = new QTableWidget(this);
  table_->setColumnCount(8);
  // Each header on two lines, its unit below: a one-line header is wider than the values under
  // it ("mean speed m/s" over "1.23 ± 0.05"), and with them the eight columns need about 750
  // px, more than the table has beside its charts at 1280 px.
  table_->setHorizontalHeaderLabels({tr("policy /\ncourse"), tr("runs"), tr("success"), tr("completion\n%"),
                                     tr("mean speed\nm/s"), tr("max speed\nm/s"), tr("max |ω|\nrad/s"),
                                     tr("time s\n(complete)")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // The row's name wraps in a column of its own width, so that success, completion and mean
  // speed stay in sight in a narrow docked table (the rest then scroll sideways).
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Fixed);
  table_->setColumnWidth(0, kNameColumnPx);
  table_->setWordWrap(true);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setMinimumSize(240, 100);
  // The x axis is the table's row number, said in the titles (an axis title would take the
  // height a docked chart needs for its plot).
  completion_ = makeChart(tr("Completion % by table row"), this);
  completion_->chart()->legend()->hide();  // one series: the title says it
  // Its two series are named under the title, in their colours: the legend below took more
  // height (docked at 900x600 it left the plot a strip with one tick label).
  speed_ = makeChart(tr("Speed m/s by table row<br><span style='color:%1'>■</span> mean  "
                        "<span style='color:%2'>■</span> max")
                         .arg(kMeanSpeedColour.name(), kMaxSpeedColour.name()),
                     this);
  speed_->chart()->legend()->hide();
  progress_->setMaximumWidth(200);
  progress_->hide();  // shown while an evaluation runs
  // The table and the two charts side by side: a low dock gives each its full height. What
  // the evaluation is doing and what came of it goes to the window's status bar (message()),
  // so the dock's layout does not change when an evaluation starts or ends.
  // The table asks for the width of its columns, the charts share what is left: at 1280 px
  // every column is in sight with charts of about 300 px each; in a narrower dock the speed
  // chart goes first (fitCharts), then the table gives way (down to its minimum) and scrolls
  // sideways. No section stretches: a
  // stretched last column would make the table ask for the width it already has, and it
  // would keep all it was ever given, the charts squeezed to their minimum.
  table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  auto* results = new QHBoxLayout;
  results->addWidget(table_, 0);
  results->addWidget(completion_, 1);
  results->addWidget(speed_, 1);
  auto* l = new QVBoxLayout(this);
  // Tight margins: docked below the world view the charts need every pixel of height.
  l->setContentsMargins(6, 4, 6, 4);
  l->setSpacing(4);
  l->addLayout(top);
  l->addLayout(results, 1);
  results_ = results;
  task_ = new BackgroundTask(this);
  connect(task_, &BackgroundTask::progress, progress_, &QProgressBar::setValue);
  connect(task_, &BackgroundTask::runningChanged, this, [this](bool on) {
    run_->setEnabled(!on);
    stop_->setEnabled(on);
    progress_->setVisible(on);
  });
  connect(run_, &QPushButton::clicked, this,
          [this] { start(target_->currentIndex(), runs_->value(), static_cast<std::uint64_t>(seed_->value())); });
  connect(stop_, &QPushButton::clicked, this, [this] { cancel(); });
  connect(other, &QPushButton::clicked, this, [this] { chooseTrackTarget(); });
  // The rows are saved with the session, and clearing them has no undo: asked first.
  connect(clear, &QPushButton::clicked, this, [this] {
    if (rows().empty()) return;
    if (QMessageBox::question(this, tr("Clear the evaluation results"),
                              tr("Clear all %1 evaluation results? They are part of the session (saved with it), and "
                                 "clearing cannot be undone.").arg(rows().size())) == QMessageBox::Yes)
      clearResults();
  });
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString p = askSaveFileName(this, tr("Save evaluation results"), "evaluations.csv", tr("CSV (*.csv)"), "csv");
    if (!p.isEmpty() && !saveResults(p)) QMessageBox::warning(this, tr("Save evaluation results"), status_);
  });
  refreshResults();
}

EvaluateView::~EvaluateView() = default;  // the task cancels and waits for its job

bool EvaluateView::running() const { return task_->running(); }

void EvaluateView::cancel() { task_->cancel(); }

void EvaluateView::setTeaching(sim::Teaching* t) {
  t_ = t;
  ++generation_;
  std::vector<Target> keep;
  for (const auto& x : targets_)
    if (!x.track_file.isEmpty()) keep.push_back(x);
  targets_.clear();
  const auto& prims = t->learner().primitives();
  for (int j = 0; j < static_cast<int>(prims.size()); ++j) {
    const QString name = QString::fromStdString(prims[static_cast<std::size_t>(j)]);
    targets_.push_back({tr("%1 primitive on its region").arg(name), core::PolicyId::dataset(j),
                        core::CourseId::region(prims[static_cast<std::size_t>(j)]), {}});
  }
  targets_.push_back({tr("scaffolded policy on the full track"), core::PolicyId::scaffold(), core::CourseId::full(), {}});
  for (const auto& x : keep) targets_.push_back(x);
  const QSignalBlocker b(target_);
  target_->clear();
  for (const auto& x : targets_) target_->addItem(x.label);
  target_->setCurrentIndex(static_cast<int>(prims.size()));
  refreshResults();
}

const std::vector<EvaluateView::Row>& EvaluateView::rows() const {
  static const std::vector<Row> none;
  return t_ ? t_->evaluations() : none;
}

void EvaluateView::chooseTrackTarget() {
  const QString p = askOpenFileName(this, tr("Track to evaluate on"), tr("Tracks (*.json)"));
  if (!p.isEmpty() && addTrackTarget(p) < 0) QMessageBox::warning(this, tr("Track"), status_);
}

void EvaluateView::say(const QString& text) {
  status_ = text;
  emit message(text);
}

int EvaluateView::addTrackTarget(const QString& p) {
  try {
    sim::Track::load(p.toStdString());
  } catch (const std::exception& e) {
    say(QString::fromStdString(e.what()));
    return -1;
  }
  targets_.push_back({tr("scaffolded policy on %1").arg(QFileInfo(p).fileName()), core::PolicyId::scaffold(),
                      core::CourseId::full(), p});
  target_->addItem(targets_.back().label);
  target_->setCurrentIndex(target_->count() - 1);
  return static_cast<int>(targets_.size()) - 1;
}

void EvaluateView::chooseCourse(const core::CourseId& c) {
  for (int i = 0; i < static_cast<int>(targets_.size()); ++i)
    if (targets_[static_cast<std::size_t>(i)].track_file.isEmpty() && targets_[static_cast<std::size_t>(i)].course == c)
      return target_->setCurrentIndex(i);
}

bool EvaluateView::start(int i, int runs, std::uint64_t seed) {
  if (running() || !t_ || i < 0 || i >= static_cast<int>(targets_.size())) return false;
  const Target tg = targets_[static_cast<std::size_t>(i)];
  if (learner_busy_) {
    say(tr("The policies are being re-derived: evaluate when that is done."));
    return false;
  }
  if (rows().size() >= core::kMaxEvaluations) {
    say(tr("The session holds %1 evaluation results, as many as it can keep: clear them (Save results... keeps a CSV "
           "first) to evaluate again.").arg(rows().size()));
    return false;
  }
  if (!t_->learner().hasData(tg.policy)) {
    say(tr("%1: no data yet, nothing to evaluate.").arg(tg.label));
    return false;
  }
  // Copies: teaching goes on while the executions run.
  auto learner = std::make_shared<core::Learner>(t_->learner());
  std::shared_ptr<sim::Track> track;
  try {
    track = std::make_shared<sim::Track>(tg.track_file.isEmpty() ? t_->arena().track() : sim::Track::load(tg.track_file.toStdString()));
  } catch (const std::exception& e) {
    say(QString::fromStdString(e.what()));
    return false;
  }
  // When in the teaching it was taken (after the latest run), so rows before and after feedback
  // can be told apart: "scaffolded policy on the full track after run #13 (N=20, seed 1)".
  const core::History& h = t_->history();
  const int after_run = h.runs.empty() ? 0 : h.runs.back().id;
  const QString when = after_run ? tr(" after run #%1").arg(after_run) : QString();
  const QString label = QString("%1%2 (N=%3, seed %4)").arg(tg.label, when).arg(runs).arg(seed);
  Row row;
  // One line, as the session keeps it (a track's file name may hold a line break); a file
  // name is at most 255 bytes, so the label stays far within kMaxEvaluationText.
  QString line = label;
  for (QChar& c : line)
    if (c.category() == QChar::Other_Control) c = ' ';
  row.label = line.toStdString();
  row.policy = learner->policyName(tg.policy);
  row.region = tg.course.region();
  row.track_file = tg.track_file.toStdString();
  row.after_run = after_run;
  row.seed = seed;
  // A scaffolded policy with an empty primitive fails where that one is needed: said with the
  // result (practice asks first; an evaluation only measures).
  const QString empty_note = tg.policy.isScaffold() ? emptyPrimitivesNote(emptyPrimitives(*learner)) : QString();
  auto out = std::make_shared<std::vector<sim::RunResult>>();
  progress_->setRange(0, runs);
  progress_->setValue(0);
  say(tr("Evaluating %1...").arg(label));
  const int jobs = std::max(1, QThread::idealThreadCount());
  const sim::EpisodeConfig episode = t_->arena().episode();
  task_->start(
      [=](const BackgroundTask::Control& c) {
        *out = sim::evaluatePolicy(*track, *learner, tg.policy, sim::courseFor(*track, tg.course), runs, seed, jobs, episode,
                                   nullptr, {c.done, c.cancel});
      },
      [this, label, row, out, empty_note, generation = generation_](BackgroundTask::Result r,
                                                                    const QString& error) mutable {
        if (r == BackgroundTask::Result::Done && generation != generation_) {
          say(tr("%1: the session it measured was closed, so the result is not kept.").arg(label));
        } else if (r == BackgroundTask::Result::Done) {
          row.summary = sim::summarize(*out);
          t_->addEvaluation(row);
          const sim::Summary& m = row.summary;
          say(tr("%1: %2 executions done: %3 complete, completion %4 %, mean speed %5 m/s.")
                  .arg(label)
                  .arg(out->size())
                  .arg(m.complete)
                  .arg(m.completion_mean, 0, 'f', 1)
                  .arg(m.speed_mean, 0, 'f', 2) +
              empty_note);
          refreshResults();
          table_->scrollToBottom();  // the new row in sight
          emit resultsChanged();
        } else {
          say(r == BackgroundTask::Result::Cancelled ? tr("Cancelled: no results recorded.") : error);
        }
        emit evaluationFinished(r == BackgroundTask::Result::Done && generation == generation_);
      });
  emit evaluationStarted(row, runs);
  return true;
}

void EvaluateView::waitIdle() { task_->wait(); }

void EvaluateView::clearResults() {
  if (!t_ || t_->evaluations().empty()) return;
  t_->clearEvaluations();
  refreshResults();
  emit resultsChanged();
}

std::string EvaluateView::resultsCsv(const std::vector<Row>& rows) {
  std::ostringstream o;
  o.precision(17);
  o << "label,runs,complete,completion_mean,completion_std,speed_mean,speed_mean_std,speed_max,speed_max_std,rot_max,"
       "rot_max_std,efficiency_mean,efficiency_std\n";
  const auto opt = [&](const std::optional<double>& x) {
    if (x) o << *x;
  };
  for (const Row& r : rows) {
    const sim::Summary& s = r.summary;
    // Quoted where needed (a track's file name may hold a comma).
    o << core::csvField(r.label) << "," << s.runs << "," << s.complete << "," << s.completion_mean << "," << s.completion_std << ","
      << s.speed_mean << "," << s.speed_mean_std << "," << s.speed_max << "," << s.speed_max_std << "," << s.rot_max << ","
      << s.rot_max_std << ",";
    opt(s.efficiency_mean);
    o << ",";
    opt(s.efficiency_std);
    o << "\n";
  }
  return o.str();
}

bool EvaluateView::saveResults(const QString& path) {
  try {
    core::writeFileAtomic(path.toStdString(), resultsCsv(rows()));
  } catch (const std::exception& e) {
    say(QString::fromStdString(e.what()));
    return false;
  }
  say(tr("Saved %1 evaluation results to %2").arg(rows().size()).arg(path));
  return true;
}

void EvaluateView::refreshResults() {
  const std::vector<Row>& all = rows();
  save_->setEnabled(!all.empty());
  table_->setRowCount(static_cast<int>(all.size()));
  for (int r = 0; r < static_cast<int>(all.size()); ++r) {
    const auto& s = all[static_cast<std::size_t>(r)].summary;
    const QStringList cells = {QString::fromStdString(all[static_cast<std::size_t>(r)].label),
                               QString::number(s.runs),
                               QString("%1%").arg(s.runs ? 100.0 * s.complete / s.runs : 0.0, 0, 'f', 1),
                               pm(s.completion_mean, s.completion_std, 1),
                               pm(s.speed_mean, s.speed_mean_std, 2),
                               pm(s.speed_max, s.speed_max_std, 2),
                               pm(s.rot_max, s.rot_max_std, 2),
                               !s.efficiency_mean ? QString("—")
                               : s.efficiency_std ? pm(*s.efficiency_mean, *s.efficiency_std, 1)
                                                  : tr("%1 (1 run)").arg(*s.efficiency_mean, 0, 'f', 1)};
    for (int c = 0; c < cells.size(); ++c) table_->setItem(r, c, new QTableWidgetItem(cells[c]));
  }
  // Bar charts across the evaluations, one category per row (numbered as in the table).
  QStringList cats;
  for (int r = 0; r < static_cast<int>(all.size()); ++r) cats << QString::number(r + 1);
  auto rebuild = [&](QChartView* view, const std::vector<std::pair<QString, std::function<double(const sim::Summary&)>>>& sets,
                     double ymax) {
    QChart* ch = view->chart();
    ch->removeAllSeries();
    for (QAbstractAxis* a : ch->axes()) ch->removeAxis(a), delete a;
    auto* series = new QBarSeries;
    double top = ymax;
    for (const auto& [name, value] : sets) {
      auto* set = new QBarSet(name);
      for (const auto& row : all) {
        *set << value(row.summary);
        top = std::max(top, value(row.summary));
      }
      series->append(set);
    }
    ch->addSeries(series);
    auto* x = new QBarCategoryAxis;
    x->append(cats.isEmpty() ? QStringList{" "} : cats);
    auto* y = new QValueAxis;
    roundAxisFitted(ch, y, std::max(1.0, top * 1.1), 5, ymax > 0);
    ch->addAxis(x, Qt::AlignBottom);
    ch->addAxis(y, Qt::AlignLeft);
    series->attachAxis(x);
    series->attachAxis(y);
  };
  rebuild(completion_, {{tr("completion %"), [](const sim::Summary& s) { return s.completion_mean; }}}, 100);
  rebuild(speed_, {{tr("mean speed"), [](const sim::Summary& s) { return s.speed_mean; }},
                   {tr("max speed"), [](const sim::Summary& s) { return s.speed_max; }}},
          0);
  const QList<QBarSet*> sets = static_cast<QBarSeries*>(speed_->chart()->series().front())->barSets();
  sets[0]->setColor(kMeanSpeedColour), sets[1]->setColor(kMaxSpeedColour);
  fitCharts();
}

// The speed chart gives way to the table in a narrow dock: its numbers are in the table's
// speed columns, which a narrow dock had scrolled out of sight (at 900 px the table showed
// only up to completion beside two charts of their minimum width).
void EvaluateView::fitCharts() {
  const QMargins m = layout()->contentsMargins();
  const int avail = width() - m.left() - m.right();
  const int both = table_->sizeHint().width() + 2 * (kChartMinWidthPx + results_->spacing());
  const bool show = avail >= both;
  if (speed_->isVisibleTo(this) != show) speed_->setVisible(show);
}

void EvaluateView::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  fitCharts();
}

}  // namespace scaffold::ui
