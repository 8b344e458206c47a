#pragma once
// A live camera view: the latest image, scaled to fit with its aspect ratio kept.
#include <QImage>
#include <QWidget>

namespace gazelab {

class ImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ImageView(const QString& placeholder, QWidget* parent = nullptr);
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  QSize sizeHint() const override { return {320, 240}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  QImage image_;
  QString placeholder_;
};

}  // namespace gazelab
