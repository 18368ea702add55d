#include "widgets/viewers/image_cache.h"

#include <QImageReader>

#include "core/flow/flo_io.h"
#include "core/util/error.h"

namespace rivage {

ImageCache::ImageCache(qint64 budget_bytes, QObject* parent)
    : QObject(parent), budget_(budget_bytes) {
  // Two decoders: a pair's two images at once, without taking every core from the GUI.
  pool_.setMaxThreadCount(2);
}

ImageCache::~ImageCache() {
  pool_.clear();
  pool_.waitForDone();
}

const ImageCache::Entry* ImageCache::touch(const QString& path) {
  auto it = entries_.find(path);
  if (it == entries_.end()) {
    prefetch({path});
    return nullptr;
  }
  it->used = ++clock_;
  return &*it;
}

QImage ImageCache::image(const QString& path) {
  const Entry* e = touch(path);
  return e ? e->image : QImage();
}

cv::Mat ImageCache::flow(const QString& path) {
  const Entry* e = touch(path);
  return e ? e->flow : cv::Mat();
}

QString ImageCache::error(const QString& path) const {
  auto it = entries_.find(path);
  return it == entries_.end() ? QString() : it->error;
}

void ImageCache::prefetch(const QStringList& paths) {
  for (const QString& path : paths) {
    if (path.isEmpty() || entries_.contains(path) || pending_.contains(path)) continue;
    pending_.insert(path);
    pool_.start([this, path] {
      Entry e;
      if (path.endsWith(QStringLiteral(".flo"))) {
        try {
          e.flow = flow::ReadFlo(path.toStdString());
          e.bytes = static_cast<qint64>(e.flow.total() * e.flow.elemSize());
        } catch (const Error& error) {
          e.error = QString::fromUtf8(error.what());
        }
      } else {
        QImageReader reader(path);
        // Painting ARGB32_Premultiplied is the raster engine's fast path.
        e.image = reader.read().convertToFormat(QImage::Format_ARGB32_Premultiplied);
        if (e.image.isNull()) e.error = tr("Cannot read %1: %2").arg(path, reader.errorString());
        e.bytes = e.image.sizeInBytes();
      }
      QMetaObject::invokeMethod(
          this, [this, path, e = std::move(e)]() mutable { store(path, std::move(e)); });
    });
  }
}

void ImageCache::clear() {
  entries_.clear();
  bytes_ = 0;
}

void ImageCache::store(const QString& path, Entry entry) {
  pending_.remove(path);
  entry.used = ++clock_;
  bytes_ += entry.bytes;
  entries_.insert(path, std::move(entry));
  evict(path);
  emit ready(path);
}

void ImageCache::evict(const QString& keep) {
  while (bytes_ > budget_ && entries_.size() > 1) {
    auto oldest = entries_.end();
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it.key() != keep && (oldest == entries_.end() || it->used < oldest->used)) oldest = it;
    if (oldest == entries_.end()) return;
    bytes_ -= oldest->bytes;
    entries_.erase(oldest);
  }
}

}  // namespace rivage
