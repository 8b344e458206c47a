#include "views/scene_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>

namespace gazelab {

namespace {

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port, const Rgb& c, double opacity = 1.0) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(port);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data, const Rgb& c, double line_width) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
  actor->GetProperty()->SetLineWidth(static_cast<float>(line_width));
  return actor;
}

}  // namespace

SceneView::SceneView(const LabConfig& lab, QWidget* parent) : QWidget(parent) {
  window_ = vtkSmartPointer<vtkRenderWindow>::New();
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(0);  // llvmpipe: multisampling halves the frame rate
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  window_->AddRenderer(renderer_);
  window_->SetSize(800, 600);
  setMinimumSize(320, 240);
  renderer_->SetBackground(0.12, 0.13, 0.16);
  // Static lab.
  addBox({1.0, 0, lab.floor_z - 0.005}, {lab.room_size.x(), lab.room_size.y(), 0.01}, lab.floor_color);
  addBox(lab.table_center - Eigen::Vector3d(0, 0, 0.02), {lab.table_size.x(), lab.table_size.y(), 0.04}, lab.table_color);
  for (const auto& m : lab.markers) addSphere(m.position, m.radius, {230, 60, 60});
  for (const auto& o : lab.objects) {
    objects_.emplace_back(o.shape == "ball" ? addSphere(o.position, o.size.x() / 2, o.color) : addBox(o.position, o.size, o.color));
    object_home_.push_back(o.position);
  }
  addBox(lab.screen_center, {0.02, lab.screen_size.x(), lab.screen_size.y()}, {40, 70, 110});
  addBox({-0.05, 0, 0.25}, {0.32, 0.32, 0.7}, {70, 70, 74});  // Baxter's torso
  for (const auto& s : lab.floor_spots) addSphere(s.position, 0.05, {90, 200, 90});

  // Participant head and gaze ray.
  auto head_src = vtkSmartPointer<vtkSphereSource>::New();
  head_src->SetRadius(1.0);
  head_src->SetThetaResolution(24);
  head_src->SetPhiResolution(16);
  head_ = actorFor(head_src->GetOutputPort(), {220, 170, 140});
  renderer_->AddActor(head_);
  gaze_ = vtkSmartPointer<vtkLineSource>::New();
  gaze_actor_ = actorFor(gaze_->GetOutputPort(), {255, 230, 40});
  gaze_actor_->GetProperty()->SetLineWidth(3.0f);
  renderer_->AddActor(gaze_actor_);
  tracked_ = vtkSmartPointer<vtkLineSource>::New();
  tracked_actor_ = actorFor(tracked_->GetOutputPort(), {255, 120, 20});
  tracked_actor_->GetProperty()->SetLineWidth(3.0f);
  tracked_actor_->SetVisibility(false);
  renderer_->AddActor(tracked_actor_);
  auto ring = vtkSmartPointer<vtkSphereSource>::New();
  ring->SetRadius(0.07);
  target_actor_ = actorFor(ring->GetOutputPort(), {255, 120, 20}, 0.45);
  target_actor_->SetVisibility(false);
  renderer_->AddActor(target_actor_);
  auto asked = vtkSmartPointer<vtkSphereSource>::New();
  asked->SetRadius(0.1);
  asked->SetThetaResolution(24);
  asked->SetPhiResolution(16);
  asked_actor_ = actorFor(asked->GetOutputPort(), {60, 230, 90}, 0.35);
  asked_actor_->SetVisibility(false);
  renderer_->AddActor(asked_actor_);

  arms_ = vtkSmartPointer<vtkPolyData>::New();
  auto tubes = vtkSmartPointer<vtkTubeFilter>::New();
  tubes->SetInputData(arms_);
  tubes->SetRadius(0.04);
  tubes->SetNumberOfSides(10);
  renderer_->AddActor(actorFor(tubes->GetOutputPort(), {150, 30, 30}));
  frusta_ = vtkSmartPointer<vtkPolyData>::New();
  renderer_->AddActor(actorFor(frusta_, {120, 220, 255}, 1.5));

  vtkCamera* cam = renderer_->GetActiveCamera();
  cam->SetPosition(0.9, -3.2, 2.0);
  cam->SetFocalPoint(0.9, 0.0, -0.1);
  cam->SetViewUp(0, 0, 1);
}

vtkActor* SceneView::addBox(const Eigen::Vector3d& c, const Eigen::Vector3d& size, const Rgb& color, double opacity) {
  auto src = vtkSmartPointer<vtkCubeSource>::New();
  src->SetCenter(c.x(), c.y(), c.z());
  src->SetXLength(size.x());
  src->SetYLength(size.y());
  src->SetZLength(size.z());
  auto actor = actorFor(src->GetOutputPort(), color, opacity);
  renderer_->AddActor(actor);
  return actor;
}

vtkActor* SceneView::addSphere(const Eigen::Vector3d& c, double radius, const Rgb& color) {
  auto src = vtkSmartPointer<vtkSphereSource>::New();
  src->SetCenter(c.x(), c.y(), c.z());
  src->SetRadius(radius);
  auto actor = actorFor(src->GetOutputPort(), color);
  renderer_->AddActor(actor);
  return actor;
}

void SceneView::showTrackedGaze(const std::optional<Ray>& gaze, const std::optional<Eigen::Vector3d>& target) {
  tracked_actor_->SetVisibility(gaze.has_value());
  if (gaze) {
    const Eigen::Vector3d a = gaze->origin, b = gaze->origin + 2.0 * gaze->direction;
    tracked_->SetPoint1(a.x(), a.y(), a.z());
    tracked_->SetPoint2(b.x(), b.y(), b.z());
    tracked_->Modified();
  }
  target_actor_->SetVisibility(target.has_value());
  if (target) target_actor_->SetPosition(target->x(), target->y(), target->z());
}

void SceneView::showAskedTarget(const std::optional<Eigen::Vector3d>& target) {
  asked_actor_->SetVisibility(target.has_value());
  if (target) asked_actor_->SetPosition(target->x(), target->y(), target->z());
}

void SceneView::showSnapshot(const LabSnapshot& s) {
  // Objects where the lab has them now (a protocol places them on markers).
  for (size_t i = 0; i < objects_.size() && i < s.object_positions.size(); ++i) {
    const Eigen::Vector3d d = s.object_positions[i] - object_home_[i];
    objects_[i]->SetPosition(d.x(), d.y(), d.z());
  }
  // Head: an ellipsoid at the head pose.
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  const Eigen::Matrix4d T = s.head_pose.matrix() * Eigen::Vector4d(0.095, 0.075, 0.115, 1.0).asDiagonal();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, T(r, c));
  head_->SetUserMatrix(m);
  // Where the participant is and looks is known only in the simulated lab (its truth).
  head_->SetVisibility(s.truth);
  gaze_actor_->SetVisibility(s.truth);
  const Eigen::Vector3d a = s.gaze.origin, b = s.gaze.origin + 2.0 * s.gaze.direction;
  gaze_->SetPoint1(a.x(), a.y(), a.z());
  gaze_->SetPoint2(b.x(), b.y(), b.z());
  gaze_->Modified();

  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& arm : s.arm_points) {
    if (arm.empty()) continue;
    lines->InsertNextCell(static_cast<int>(arm.size()));
    for (const auto& p : arm) lines->InsertCellPoint(pts->InsertNextPoint(p.x(), p.y(), p.z()));
  }
  arms_->SetPoints(pts);
  arms_->SetLines(lines);
  arms_->Modified();

  // Camera frusta: the Kinect and the active head's two cameras, 0.3 m deep.
  auto fpts = vtkSmartPointer<vtkPoints>::New();
  auto flines = vtkSmartPointer<vtkCellArray>::New();
  for (const Pose* pose : {&s.kinect_pose, &s.head_camera_pose[0], &s.head_camera_pose[1]}) {
    const vtkIdType o = fpts->InsertNextPoint(pose->translation().data());
    vtkIdType corner[4];
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d p = *pose * Eigen::Vector3d((i & 1 ? 1 : -1) * 0.18, (i & 2 ? 1 : -1) * 0.135, 0.3);
      corner[i] = fpts->InsertNextPoint(p.data());
      const vtkIdType edge[2] = {o, corner[i]};
      flines->InsertNextCell(2, edge);
    }
    const int order[5] = {0, 1, 3, 2, 0};
    for (int i = 0; i < 4; ++i) {
      const vtkIdType edge[2] = {corner[order[i]], corner[order[i + 1]]};
      flines->InsertNextCell(2, edge);
    }
  }
  frusta_->SetPoints(fpts);
  frusta_->SetLines(flines);
  frusta_->Modified();
  renderImage();
}

SceneView::~SceneView() { window_->Finalize(); }

void SceneView::renderImage() {
  const qreal dpr = devicePixelRatioF();
  const int w = std::max(16, static_cast<int>(width() * dpr)), h = std::max(16, static_cast<int>(height() * dpr));
  const int* cur = window_->GetSize();
  if (cur[0] != w || cur[1] != h) window_->SetSize(w, h);
  window_->Render();
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window_->GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, pixels);
  // VTK's rows run bottom-up.
  QImage img(pixels->GetPointer(0), w, h, 4 * w, QImage::Format_RGBA8888);
  image_ = img.mirrored(false, true).convertToFormat(QImage::Format_RGB32);
  image_.setDevicePixelRatio(dpr);
  update();
}

void SceneView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  if (image_.isNull()) p.fillRect(rect(), QColor(31, 33, 41));
  else p.drawImage(rect(), image_);
}

void SceneView::resizeEvent(QResizeEvent*) { renderImage(); }

void SceneView::mousePressEvent(QMouseEvent* e) { last_mouse_ = e->pos(); }

void SceneView::mouseMoveEvent(QMouseEvent* e) {
  const QPoint d = e->pos() - last_mouse_;
  last_mouse_ = e->pos();
  vtkCamera* cam = renderer_->GetActiveCamera();
  cam->Azimuth(-0.4 * d.x());
  cam->Elevation(0.4 * d.y());
  cam->OrthogonalizeViewUp();
  renderImage();
}

void SceneView::wheelEvent(QWheelEvent* e) {
  renderer_->GetActiveCamera()->Dolly(e->angleDelta().y() > 0 ? 1.1 : 1 / 1.1);
  renderImage();
}

}  // namespace gazelab
