#include "render/video.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "assets/output_file.h"
#include "render/av_error.h"
#include "render/error.h"

namespace finwing::render {
namespace {

void SyncFile(const std::string& path, const std::string& what) {
  const int fd = open(path.c_str(), O_RDONLY);
  if (fd < 0 || fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) close(fd);
    throw RenderError(what + ": cannot sync " + path + " (" + reason + ")");
  }
  close(fd);
}

}  // namespace

struct VideoWriter::Impl {
  std::string path;
  VideoSettings settings;
  std::unique_ptr<assets::OutputFile> file;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  bool header_written = false;
  bool closed = false;
  // Conversion and encoding run on a thread of their own, overlapping the
  // rendering of the next frames; one encoder fed in order keeps the bytes
  // independent of the timing.
  std::thread worker;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Image> queue;  // frames waiting, at most kQueued
  bool no_more = false;
  std::exception_ptr error;
  long pts = 0;
  static constexpr size_t kQueued = 4;

  ~Impl() {
    Join(false);
    if (sws) sws_freeContext(sws);
    if (frame) av_frame_free(&frame);
    if (packet) av_packet_free(&packet);
    if (codec) avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  void Check(int code, const std::string& what) const {
    if (code < 0) {
      throw RenderError("--video " + path + ": " + what + " failed (" +
                        AvError(code) + ")");
    }
  }

  void Work() {
    while (true) {
      Image image;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return !queue.empty() || no_more; });
        if (queue.empty()) return;
        image = std::move(queue.front());
        queue.pop_front();
      }
      changed.notify_all();
      try {
        EncodeImage(image);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        error = std::current_exception();
        changed.notify_all();
        return;
      }
    }
  }

  // Lets the worker encode the frames queued and waits for it; `rethrow`:
  // its error, if any, becomes the caller's.
  void Join(bool rethrow) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      no_more = true;
    }
    changed.notify_all();
    if (worker.joinable()) worker.join();
    if (rethrow && error) std::rethrow_exception(error);
  }

  void EncodeImage(const Image& image) {
    Check(av_frame_make_writable(frame), "preparing a frame");
    const uint8_t* src[1] = {image.rgb.data()};
    const int stride[1] = {3 * image.width};
    sws_scale(sws, src, stride, 0, image.height, frame->data, frame->linesize);
    frame->pts = pts++;
    Encode(frame);
  }

  // Sends `f` (nullptr: flush) and writes every packet the encoder returns.
  void Encode(AVFrame* f) {
    Check(avcodec_send_frame(codec, f), "encoding");
    while (true) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      Check(r, "encoding");
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      Check(av_interleaved_write_frame(format, packet), "writing");
    }
  }
};

void CheckVideoSettings(const std::string& path,
                        const VideoSettings& settings) {
  if (settings.width % 2 || settings.height % 2 || settings.width < 2 ||
      settings.height < 2) {
    throw RenderError("--video " + path + ": H.264 (yuv420p) needs an even " +
                      "width and height; got " +
                      std::to_string(settings.width) + "x" +
                      std::to_string(settings.height));
  }
  if (!(settings.fps > 0 && settings.fps <= 240)) {
    throw RenderError("--fps " + std::to_string(settings.fps) +
                      ": expected a frame rate in (0, 240]");
  }
  if (!avcodec_find_encoder_by_name("libx264")) {
    throw RenderError(
        "--video " + path + ": this libavcodec has no libx264 H.264 encoder " +
        "(Debian's libavcodec59 normally has it); write PNG frames with " +
        "--frames DIR instead");
  }
}

VideoWriter::VideoWriter(const std::string& path, const VideoSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.path = path;
  v.settings = settings;
  CheckVideoSettings(path, settings);
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  // libx264 reports its settings on every open; keep stderr for errors and
  // the progress bar.
  av_log_set_level(AV_LOG_ERROR);
  v.file = std::make_unique<assets::OutputFile>(path, "--video");
  v.Check(avformat_alloc_output_context2(&v.format, nullptr, "mp4",
                                         v.file->temp_path().c_str()),
          "opening the MP4 muxer");
  // No "encoder: Lavf..." tag: the bytes stay the same across versions.
  v.format->flags |= AVFMT_FLAG_BITEXACT;
  v.stream = avformat_new_stream(v.format, nullptr);
  v.codec = avcodec_alloc_context3(encoder);
  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (!v.stream || !v.codec || !v.frame || !v.packet) {
    throw RenderError("--video " + path + ": out of memory");
  }
  const AVRational rate = av_d2q(settings.fps, 100000);
  v.codec->width = settings.width;
  v.codec->height = settings.height;
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  v.codec->time_base = av_inv_q(rate);
  v.codec->framerate = rate;
  v.codec->gop_size = settings.keyframe_interval > 0
                          ? settings.keyframe_interval
                          : 2 * static_cast<int>(std::lround(settings.fps));
  // x264's frame threads and lookahead split the work by the thread count,
  // which changes the bytes; one thread gives the same file everywhere.
  v.codec->thread_count = 1;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) {
    v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  av_opt_set(v.codec->priv_data, "preset", "veryfast", 0);
  av_opt_set_int(v.codec->priv_data, "crf", settings.crf, 0);
  // stitchable: headers independent of the content, so that segments join
  // into one stream. mbtree=0: x264 0.164's macroblock tree reads memory it
  // never wrote at small sizes (160x120, 320x240), so the bytes changed
  // from run to run (malloc-perturbed runs show it). Without it a tuna clip
  // at crf 20 is 1.6 times the bytes and 3.8 dB PSNR sharper; at equal PSNR
  // about 10 % more bytes.
  av_opt_set(v.codec->priv_data, "x264-params", "stitchable=1:mbtree=0", 0);
  v.Check(avcodec_open2(v.codec, encoder, nullptr), "opening libx264");
  v.Check(avcodec_parameters_from_context(v.stream->codecpar, v.codec),
          "setting the stream parameters");
  v.stream->time_base = v.codec->time_base;
  v.stream->avg_frame_rate = rate;
  v.Check(
      avio_open(&v.format->pb, v.file->temp_path().c_str(), AVIO_FLAG_WRITE),
      "opening the file");
  v.Check(avformat_write_header(v.format, nullptr), "writing the MP4 header");
  v.header_written = true;
  v.frame->format = v.codec->pix_fmt;
  v.frame->width = settings.width;
  v.frame->height = settings.height;
  v.Check(av_frame_get_buffer(v.frame, 0), "allocating a frame");
  v.sws = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGB24,
                         settings.width, settings.height, AV_PIX_FMT_YUV420P,
                         SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!v.sws) throw RenderError("--video " + path + ": swscale setup failed");
  v.worker = std::thread([&v] { v.Work(); });
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::Add(const Image& image) {
  Impl& v = *impl_;
  if (v.closed) throw RenderError("--video " + v.path + ": already closed");
  if (image.width != v.settings.width || image.height != v.settings.height) {
    throw RenderError("--video " + v.path + ": frame size differs from " +
                      "the video's");
  }
  {
    std::unique_lock<std::mutex> lock(v.mutex);
    v.changed.wait(lock,
                   [&] { return v.queue.size() < Impl::kQueued || v.error; });
    if (v.error) std::rethrow_exception(v.error);
    v.queue.push_back(image);
  }
  v.changed.notify_all();
  ++frames_;
}

void VideoWriter::Close() {
  Impl& v = *impl_;
  if (v.closed) return;
  v.Join(true);
  v.Encode(nullptr);
  v.Check(av_write_trailer(v.format), "writing the MP4 index");
  v.Check(avio_closep(&v.format->pb), "closing the file");
  // On disk before the rename, so that a file under its final name is whole
  // even after a crash of the machine.
  SyncFile(v.file->temp_path(), "--video " + v.path);
  v.file->Commit();
  v.closed = true;
}

}  // namespace finwing::render
