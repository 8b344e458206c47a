#include "views/image_view.h"

#include <QPainter>

namespace gazelab {

ImageView::ImageView(const QString& placeholder, QWidget* parent) : QWidget(parent), placeholder_(placeholder) {
  setMinimumSize(160, 120);
}

void ImageView::setImage(const QImage& image) {
  image_ = image;
  update();
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(20, 20, 24));
  if (image_.isNull()) {
    p.setPen(Qt::lightGray);
    p.drawText(rect(), Qt::AlignCenter, placeholder_);
    return;
  }
  const QSize s = image_.size().scaled(size(), Qt::KeepAspectRatio);
  const QRect target(QPoint((width() - s.width()) / 2, (height() - s.height()) / 2), s);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(target, image_);
}

}  // namespace gazelab
