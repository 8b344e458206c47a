#pragma once
// The 3D view of the lab: room, table, markers, objects, screen, the robot's arms, the
// participant's head and live gaze ray, and the cameras' frusta.
//
// VTK 9.1's Qt module is built for Qt 5; hosting VTK in a QOpenGLWidget of our own gave garbage
// under Xvfb here, so VTK renders into an offscreen window whose image the widget paints
// (the fallback of ../shared/notes/vtk-in-qt6.md). Dragging orbits the camera, the wheel zooms.
#include <QImage>
#include <QWidget>
#include <vtkSmartPointer.h>

#include <vector>

#include "config/lab_config.h"
#include "lab/lab_runner.h"

class vtkActor;
class vtkLineSource;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

namespace gazelab {

class SceneView : public QWidget {
  Q_OBJECT
 public:
  SceneView(const LabConfig& lab, QWidget* parent = nullptr);
  ~SceneView() override;
  void showSnapshot(const LabSnapshot& s);
  // The tracker's gaze ray (orange, beside the lab's own in yellow) and the target it is on,
  // highlighted; shown from the next snapshot on. Nothing hides them.
  void showTrackedGaze(const std::optional<Ray>& gaze, const std::optional<Eigen::Vector3d>& target);
  // The target a running protocol asks the participant to look at (green); nothing hides it.
  void showAskedTarget(const std::optional<Eigen::Vector3d>& target);
  const QImage& image() const { return image_; }
  QSize sizeHint() const override { return {800, 600}; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  vtkActor* addBox(const Eigen::Vector3d& center, const Eigen::Vector3d& size, const Rgb& color, double opacity = 1.0);
  vtkActor* addSphere(const Eigen::Vector3d& center, double radius, const Rgb& color);
  void renderImage();

  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  QImage image_;
  QPoint last_mouse_;

  vtkSmartPointer<vtkActor> head_;
  vtkSmartPointer<vtkLineSource> gaze_;
  vtkSmartPointer<vtkActor> gaze_actor_;
  vtkSmartPointer<vtkLineSource> tracked_;
  vtkSmartPointer<vtkActor> tracked_actor_, target_actor_, asked_actor_;
  std::vector<vtkSmartPointer<vtkActor>> objects_;  // the lab file's, in its order
  std::vector<Eigen::Vector3d> object_home_;
  vtkSmartPointer<vtkPolyData> arms_, frusta_;
};

}  // namespace gazelab
