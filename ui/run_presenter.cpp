#include "ui/run_presenter.h"

#include <QDockWidget>
#include <algorithm>

#include "sim/support_map.h"
#include "ui/camera_panel.h"
#include "ui/feedback_dock.h"
#include "ui/history_dock.h"
#include "ui/playback_dock.h"
#include "ui/selection_view.h"
#include "ui/speed_plot.h"
#include "ui/world_view.h"

namespace scaffold::ui {

RunPresenter::RunPresenter(Widgets w, QObject* parent) : QObject(parent), w_(w) {
  connect(w_.view, &WorldView::selectionChanged, this, &RunPresenter::select);
  connect(w_.playback, &PlaybackDock::rangeSelected, this, &RunPresenter::select);
  connect(w_.playback, &PlaybackDock::stepChanged, this, [this](int k) {
    updatePath();
    if (w_.camera_dock->isVisible()) w_.camera->setStep(k);
  });
  connect(w_.camera_dock, &QDockWidget::visibilityChanged, this, [this](bool on) {
    if (on) w_.camera->setStep(w_.playback->step());
  });
  connect(w_.feedback, &FeedbackDock::choiceChanged, this, &RunPresenter::updatePreview);
}

void RunPresenter::setTeaching(const sim::Teaching* t) {
  t_ = t;
  shown_ = -1;
  first_ = last_ = -1;
  w_.view->setTrack(&t_->arena().track());
  w_.view->scene().path.clear();
  w_.view->scene().robot.reset();
}

const core::RunRecord* RunPresenter::shownRun() const { return t_ ? t_->history().find(shown_) : nullptr; }

std::optional<core::FeedbackItem> RunPresenter::selectedItem() const {
  if (first_ < 0) return std::nullopt;
  return w_.feedback->item(first_, last_);
}

void RunPresenter::show(const core::RunRecord* r, std::optional<int> step) {
  if (!r) return;
  shown_ = r->id;
  w_.history->select(r->id);
  w_.playback->setRun(*r, step);
  w_.view->scene().highlight_region = r->course.region();
  w_.selection->setRun(&t_->arena().track(), r, t_->learner().primitives());
  w_.camera->setRun(&t_->arena().track(), &t_->arena().camera(), r);
  if (w_.camera_dock->isVisible()) w_.camera->setStep(w_.playback->step());
  if (last_ >= static_cast<int>(r->trace.size())) first_ = last_ = -1;
  updatePath();
  updatePreview();
}

void RunPresenter::refresh() {
  if (support_on_) updateSupportMap();
  if (const core::RunRecord* r = shownRun()) return show(r);
  // The shown run is gone (a deleted demonstration, an undone practice run): show none.
  shown_ = -1;
  first_ = last_ = -1;
  w_.playback->setRun(core::RunRecord{});
  w_.view->setSelection(-1, -1);
  w_.playback->plot()->setSelection(-1, -1);
  w_.view->scene().path.clear();
  w_.view->scene().robot.reset();
  updatePreview();
}

void RunPresenter::play() { w_.playback->playFromStart(); }

void RunPresenter::setColouring(bool by_selection) {
  by_selection_ = by_selection;
  w_.playback->setLegend(by_selection);
  updatePath();
}

void RunPresenter::select(int first, int last) {
  first_ = first, last_ = last;
  w_.view->setSelection(first, last);
  w_.playback->plot()->setSelection(first, last);
  updatePreview();
}

void RunPresenter::updatePath() {
  const core::RunRecord* r = shownRun();
  Scene& sc = w_.view->scene();
  sc.path.clear();
  if (!r) return w_.view->redraw();
  const int n_levels = static_cast<int>(t_->learner().config().support.kappas.size());
  const int shown = std::min<int>(w_.playback->step() + 1, static_cast<int>(r->trace.size()));
  setRunPath(sc, *r, by_selection_, t_->learner().primitiveCount(), n_levels, shown - 1);
  sc.sel_first = first_, sc.sel_last = std::min(last_, shown - 1);
  w_.view->redraw();
}

void RunPresenter::updatePreview() {
  const core::RunRecord* r = shownRun();
  w_.view->scene().ghost.clear();
  w_.playback->plot()->setPreview(-1, {}, {});
  if (!r || first_ < 0 || last_ >= static_cast<int>(r->trace.size())) {
    w_.feedback->showNoSelection();
    return w_.view->redraw();
  }
  std::vector<QString> names;
  for (int j : sim::segmentPolicies(*r, first_, last_))
    names.push_back(j < 0 ? tr("teleoperation") : QString::fromStdString(t_->learner().dataset(j).name));
  std::optional<sim::CorrectionPreview> p;
  if (r->full_trace) p = t_->preview(*r, w_.feedback->item(first_, last_));
  w_.feedback->showSegment(*r, first_, last_, p ? &*p : nullptr, names);
  if (p) {
    w_.view->scene().ghost = p->ghost;
    std::vector<double> v, w;
    for (const auto& a : p->corrected) v.push_back(a[0]), w.push_back(a[1]);
    w_.playback->plot()->setPreview(first_, v, w);
  }
  w_.view->redraw();
}

void RunPresenter::setSupportMap(bool on, double speed) {
  support_on_ = on, support_speed_ = speed;
  updateSupportMap();
}

void RunPresenter::updateSupportMap() {
  Scene& sc = w_.view->scene();
  sc.support_map.clear();
  if (support_on_ && t_) {
    sim::SupportMapConfig cfg;
    cfg.speed = support_speed_;
    const auto& kappas = t_->learner().config().support.kappas;
    const sim::Arena& a = t_->arena();
    const auto m = sim::supportMap(a.track(), a.camera(), t_->learner(), a.course(core::CourseId::full()), cfg);
    const int weak = ui::setSupportMap(sc, m, static_cast<int>(kappas.size()));
    emit message(m.empty() ? tr("Support map: no data yet.")
                           : tr("Support map at %1 m/s: %2% of the centreline beyond τ(κ=%3) (red).")
                                 .arg(cfg.speed, 0, 'f', 1)
                                 .arg(100.0 * weak / static_cast<double>(m.size()), 0, 'f', 0)
                                 .arg(kappas.back()),
                 6000);
  }
  w_.view->redraw();
}

void RunPresenter::beginDemo(const core::CourseId& c) {
  Scene& sc = w_.view->scene();
  sc.path.clear();
  sc.highlight_region = c.region();
  w_.view->setSelection(-1, -1);
  w_.view->setFocus();
}

void RunPresenter::demoStepped(const sim::Episode& e) {
  Scene& sc = w_.view->scene();
  if (!e.trace().empty()) {
    const auto& s = e.trace().back();
    sc.path.push_back({static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.theta), {0.3f, 0.3f, 0.35f, 1}});
  }
  sc.robot = e.pose();
  w_.view->redraw();
}

}  // namespace scaffold::ui
