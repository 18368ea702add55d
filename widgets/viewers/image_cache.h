#pragma once

#include <QHash>
#include <QImage>
#include <QObject>
#include <QSet>
#include <QStringList>
#include <QThreadPool>
#include <cstdint>

#include <opencv2/core/mat.hpp>

namespace rivage {

// Decoded images (and .flo flows) by path, decoded ahead on worker threads and kept within a
// memory budget, least recently used first out. GUI thread only; the decoding never runs on
// it, and QPixmaps are made by the viewers, on the GUI thread.
class ImageCache : public QObject {
  Q_OBJECT

 public:
  static constexpr qint64 kDefaultBudgetBytes = 256ll << 20;

  explicit ImageCache(qint64 budget_bytes = kDefaultBudgetBytes, QObject* parent = nullptr);
  ~ImageCache() override;  // drops queued work, waits for the running decodes

  // The decoded image, or a null one while it decodes (ready() follows) or when it failed
  // (error() says why). Paths ending in ".flo" decode as flows: see flow().
  QImage image(const QString& path);
  cv::Mat flow(const QString& path);
  // Whether the path is decoded (or failed) and kept.
  bool contains(const QString& path) const { return entries_.contains(path); }
  QString error(const QString& path) const;
  // Queues decoding of what is not yet kept, in this order, without touching recency.
  void prefetch(const QStringList& paths);
  // Forgets every decoded image (decodes under way still land).
  void clear();
  qint64 bytes() const { return bytes_; }
  qint64 budget() const { return budget_; }
  int pending() const { return static_cast<int>(pending_.size()); }

 signals:
  // `path` was decoded (or failed).
  void ready(const QString& path);

 private:
  struct Entry {
    QImage image;
    cv::Mat flow;
    QString error;
    qint64 bytes = 0;
    uint64_t used = 0;
  };
  const Entry* touch(const QString& path);
  void store(const QString& path, Entry entry);
  void evict(const QString& keep);

  QThreadPool pool_;
  qint64 budget_;
  qint64 bytes_ = 0;
  uint64_t clock_ = 0;
  QHash<QString, Entry> entries_;
  QSet<QString> pending_;
};

}  // namespace rivage
