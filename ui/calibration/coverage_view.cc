#include "coverage_view.h"

#include <QPainter>
#include <algorithm>

namespace gazelab {

CoverageView::CoverageView(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 110); }

void CoverageView::setCoverage(const Coverage& c) {
  coverage_ = c;
  update();
}

void CoverageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  const QString names[4] = {tr("X"), tr("Y"), tr("Size"), tr("Skew")};
  const int map = std::min(height() - 10, 100), bar_w = width() - map - 70;
  for (int i = 0; i < 4; ++i) {
    const int y = 8 + i * 24;
    p.setPen(palette().windowText().color());
    p.drawText(QRect(4, y, 40, 18), Qt::AlignVCenter, names[i]);
    const QRect bar(46, y + 2, bar_w, 14);
    p.fillRect(bar, QColor(220, 220, 220));
    const double f = coverage_.progress[static_cast<size_t>(i)];
    p.fillRect(QRect(bar.x(), bar.y(), static_cast<int>(f * bar.width()), bar.height()), f >= 1.0 ? QColor(60, 170, 60) : QColor(220, 160, 40));
    p.drawRect(bar);
  }
  // The image's cells: darker where more views covered it; red where none has.
  const int cell = map / 4, x0 = width() - 4 * cell - 6, y0 = 6;
  for (int k = 0; k < 16; ++k) {
    const int n = coverage_.cells[static_cast<size_t>(k)];
    const QRect r(x0 + (k % 4) * cell, y0 + (k / 4) * cell, cell - 1, cell - 1);
    p.fillRect(r, n == 0 ? QColor(230, 120, 110) : QColor::fromHsv(120, std::min(255, 60 + 40 * n), 200));
    p.setPen(Qt::black);
    p.drawText(r, Qt::AlignCenter, QString::number(n));
  }
}

}  // namespace gazelab
