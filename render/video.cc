#include "render/video.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "assets/output_file.h"
#include "render/error.h"

namespace finwing::render {
namespace {

std::string AvError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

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

  ~Impl() {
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
                          : 2 * static_cast<int>(settings.fps + 0.5);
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
  // from run to run (malloc-perturbed runs show it); it costs a few percent
  // of bit rate at the same crf.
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
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::Add(const Image& image) {
  Impl& v = *impl_;
  if (v.closed) throw RenderError("--video " + v.path + ": already closed");
  if (image.width != v.settings.width || image.height != v.settings.height) {
    throw RenderError("--video " + v.path + ": frame size differs from " +
                      "the video's");
  }
  v.Check(av_frame_make_writable(v.frame), "preparing a frame");
  const uint8_t* src[1] = {image.rgb.data()};
  const int stride[1] = {3 * image.width};
  sws_scale(v.sws, src, stride, 0, image.height, v.frame->data,
            v.frame->linesize);
  v.frame->pts = frames_++;
  v.Encode(v.frame);
}

void VideoWriter::Close() {
  Impl& v = *impl_;
  if (v.closed) return;
  v.Encode(nullptr);
  v.Check(av_write_trailer(v.format), "writing the MP4 index");
  v.Check(avio_closep(&v.format->pb), "closing the file");
  // On disk before the rename, so that a file under its final name is whole
  // even after a crash of the machine.
  SyncFile(v.file->temp_path(), "--video " + v.path);
  v.file->Commit();
  v.closed = true;
}

namespace {

// One part being read, closed on every path out.
struct Input {
  AVFormatContext* format = nullptr;
  ~Input() { avformat_close_input(&format); }
};

bool SameExtradata(const AVCodecParameters* a, const AVCodecParameters* b) {
  return a->extradata_size == b->extradata_size &&
         std::memcmp(a->extradata, b->extradata, a->extradata_size) == 0 &&
         a->width == b->width && a->height == b->height &&
         a->codec_id == b->codec_id;
}

}  // namespace

void JoinVideos(const std::vector<std::string>& parts, const std::string& path,
                double fps) {
  if (parts.empty()) throw RenderError("--video " + path + ": no frames");
  const std::string what = "--video " + path;
  auto check = [&](int code, const std::string& step) {
    if (code < 0) {
      throw RenderError(what + ": " + step + " failed (" + AvError(code) + ")");
    }
  };
  assets::OutputFile file(path, "--video");
  struct Output {
    AVFormatContext* format = nullptr;
    AVPacket* packet = av_packet_alloc();
    ~Output() {
      av_packet_free(&packet);
      if (format) {
        if (format->pb) avio_closep(&format->pb);
        avformat_free_context(format);
      }
    }
  } out;
  check(avformat_alloc_output_context2(&out.format, nullptr, "mp4",
                                       file.temp_path().c_str()),
        "opening the MP4 muxer");
  out.format->flags |= AVFMT_FLAG_BITEXACT;
  AVStream* os = avformat_new_stream(out.format, nullptr);
  if (!os || !out.packet) throw RenderError(what + ": out of memory");
  const AVRational rate = av_d2q(fps, 100000);
  const AVRational frame_time = av_inv_q(rate);
  int64_t frames_before = 0;  // frames of the parts already copied
  for (size_t i = 0; i < parts.size(); ++i) {
    Input in;
    check(avformat_open_input(&in.format, parts[i].c_str(), nullptr, nullptr),
          "opening " + parts[i]);
    if (in.format->nb_streams != 1 ||
        in.format->streams[0]->codecpar->codec_type != AVMEDIA_TYPE_VIDEO) {
      throw RenderError(what + ": " + parts[i] + " is not one video stream");
    }
    const AVStream* is = in.format->streams[0];
    if (i == 0) {
      check(avcodec_parameters_copy(os->codecpar, is->codecpar),
            "copying the stream parameters");
      os->codecpar->codec_tag = 0;
      os->time_base = is->time_base;
      os->avg_frame_rate = rate;
      check(
          avio_open(&out.format->pb, file.temp_path().c_str(), AVIO_FLAG_WRITE),
          "opening the file");
      check(avformat_write_header(out.format, nullptr),
            "writing the MP4 header");
    } else if (!SameExtradata(os->codecpar, is->codecpar)) {
      throw RenderError(what + ": " + parts[i] + " was encoded with other " +
                        "settings than " + parts[0]);
    }
    const int64_t offset =
        av_rescale_q(frames_before, frame_time, is->time_base);
    AVPacket* p = out.packet;
    while (av_read_frame(in.format, p) >= 0) {
      if (p->pts != AV_NOPTS_VALUE) p->pts += offset;
      if (p->dts != AV_NOPTS_VALUE) p->dts += offset;
      av_packet_rescale_ts(p, is->time_base, os->time_base);
      p->stream_index = os->index;
      p->pos = -1;
      ++frames_before;
      check(av_write_frame(out.format, p), "writing");
      av_packet_unref(p);
    }
  }
  check(av_write_trailer(out.format), "writing the MP4 index");
  check(avio_closep(&out.format->pb), "closing the file");
  file.Commit();
}

VideoInfo ReadVideoInfo(const std::string& path) {
  AVFormatContext* format = nullptr;
  int r = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
  if (r < 0)
    throw RenderError(path + ": cannot open video (" + AvError(r) + ")");
  struct Closer {
    AVFormatContext** f;
    AVCodecContext* c = nullptr;
    AVPacket* p = nullptr;
    AVFrame* fr = nullptr;
    ~Closer() {
      if (fr) av_frame_free(&fr);
      if (p) av_packet_free(&p);
      if (c) avcodec_free_context(&c);
      avformat_close_input(f);
    }
  } closer{&format};
  r = avformat_find_stream_info(format, nullptr);
  if (r < 0) throw RenderError(path + ": no stream info (" + AvError(r) + ")");
  const AVCodec* decoder = nullptr;
  const int index =
      av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (index < 0 || !decoder) throw RenderError(path + ": no video stream");
  AVStream* stream = format->streams[index];
  VideoInfo info;
  info.width = stream->codecpar->width;
  info.height = stream->codecpar->height;
  info.fps = av_q2d(stream->avg_frame_rate);
  info.codec = avcodec_get_name(stream->codecpar->codec_id);
  if (format->duration > 0) {
    info.duration = static_cast<double>(format->duration) / AV_TIME_BASE;
  }
  closer.c = avcodec_alloc_context3(decoder);
  closer.p = av_packet_alloc();
  closer.fr = av_frame_alloc();
  avcodec_parameters_to_context(closer.c, stream->codecpar);
  r = avcodec_open2(closer.c, decoder, nullptr);
  if (r < 0)
    throw RenderError(path + ": cannot open decoder (" + AvError(r) + ")");
  auto drain = [&] {
    while (avcodec_receive_frame(closer.c, closer.fr) >= 0) {
      const double t =
          closer.fr->best_effort_timestamp * av_q2d(stream->time_base);
      if (info.frames++ == 0) info.first_time = t;
      info.last_time = t;
    }
  };
  while (av_read_frame(format, closer.p) >= 0) {
    if (closer.p->stream_index == index) {
      avcodec_send_packet(closer.c, closer.p);
      drain();
    }
    av_packet_unref(closer.p);
  }
  avcodec_send_packet(closer.c, nullptr);
  drain();
  return info;
}

}  // namespace finwing::render
