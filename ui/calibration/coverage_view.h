#pragma once
// The capture's coverage as an operator reads it: X, Y, Size and Skew bars (ROS
// camera_calibration's four measures) and a 4x4 map of the image shaded by how many views'
// boards covered each cell.
#include <QWidget>

#include "calibration/view_coverage.h"

namespace gazelab {

class CoverageView : public QWidget {
  Q_OBJECT
 public:
  explicit CoverageView(QWidget* parent = nullptr);
  void setCoverage(const Coverage& c);
  const Coverage& coverage() const { return coverage_; }
  QSize sizeHint() const override { return {260, 120}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  Coverage coverage_;
};

}  // namespace gazelab
