#include "image/image_io.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenImageIO/color.h>
#include <OpenImageIO/fmath.h>
#include <openexr.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <functional>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "core/atomic_file.h"
#include "core/regular_file.h"
#include "core/sha256.h"

namespace cc {
namespace {

std::string lower_extension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// "YYYY:MM:DD HH:MM:SS" in local time, the capture date OpenImageIO stamps into an EXR.
std::string cap_date() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char text[32];
    std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &local);
    return text;
}

Imf::FrameBuffer rgb_frame_buffer(float* pixels, const Imath::Box2i& window) {
    const std::size_t width = static_cast<std::size_t>(window.max.x - window.min.x + 1);
    const std::size_t x_stride = 3 * sizeof(float), y_stride = width * x_stride;
    // OpenEXR addresses a pixel (x, y) of the data window at base + x·xStride + y·yStride.
    char* base = reinterpret_cast<char*>(pixels) -
                 static_cast<std::ptrdiff_t>(window.min.x) * static_cast<std::ptrdiff_t>(x_stride) -
                 static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(y_stride);
    Imf::FrameBuffer fb;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), x_stride, y_stride));
    }
    return fb;
}

void write_exr(const Image& image, const std::filesystem::path& tmp, const ImageMetadata& metadata,
               ExrCompression compression) {
    Imf::Header header(image.width, image.height);
    header.compression() =
        compression == ExrCompression::kZip ? Imf::ZIP_COMPRESSION : Imf::NO_COMPRESSION;
    for (const char* name : {"R", "G", "B"})
        header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    Imf::addCapDate(header, cap_date());
    for (const auto& [key, value] : metadata) header.insert(key, Imf::StringAttribute(value));
    // On the calling thread: OpenEXR's thread pool made both the uncompressed and the ZIP write of
    // a 1024² image slower here (docs/performance.md, section 2).
    Imf::OutputFile out(tmp.c_str(), header, 0);
    out.setFrameBuffer(
        rgb_frame_buffer(const_cast<float*>(image.pixels.data()), header.dataWindow()));
    out.writePixels(image.height);
}

// The header through OpenEXR's core library, which reads the header alone (the C++ InputFile also
// reads the chunk offset table, one entry per block of rows, whatever the header claims).
ImageHeader read_exr_header(const std::filesystem::path& file) {
    std::string error;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    // Strict: an attribute whose declared size the file cannot hold is an error, not skipped.
    // Skipped, the C++ InputFile that decodes afterwards zero-fills a string attribute to its
    // declared size (1.8 GB for a 751-byte file: tests/fuzz/exr_regressions).
    init.flags |= EXR_CONTEXT_FLAG_STRICT_HEADER;
    init.user_data = &error;
    init.error_handler_fn = [](exr_const_context_t ctxt, exr_result_t, const char* message) {
        void* user = nullptr;
        if (exr_get_user_data(ctxt, &user) == EXR_ERR_SUCCESS && user) {
            static_cast<std::string*>(user)->assign(message);
        }
    };
    exr_context_t ctxt = nullptr;
    const exr_result_t started = exr_start_read(&ctxt, file.c_str(), &init);
    struct Finish {
        exr_context_t* c;
        ~Finish() { exr_finish(c); }
    } finish{&ctxt};
    if (started != EXR_ERR_SUCCESS) {
        throw std::runtime_error(error.empty() ? exr_get_default_error_message(started) : error);
    }
    exr_attr_box2i_t data{}, display{};
    const exr_attr_chlist_t* channels = nullptr;
    if (exr_get_data_window(ctxt, 0, &data) != EXR_ERR_SUCCESS ||
        exr_get_display_window(ctxt, 0, &display) != EXR_ERR_SUCCESS ||
        exr_get_channels(ctxt, 0, &channels) != EXR_ERR_SUCCESS || !channels) {
        throw std::runtime_error(error.empty() ? "no data window, display window or channels"
                                               : error);
    }
    const auto window = [](const exr_attr_box2i_t& b) {
        return ImageWindow{b.min.x, b.min.y, std::int64_t{b.max.x} - b.min.x + 1,
                           std::int64_t{b.max.y} - b.min.y + 1};
    };
    ImageHeader header{window(data), window(display), {}};
    for (int c = 0; c < channels->num_channels; ++c) {
        header.channels.emplace_back(channels->entries[c].name.str,
                                     static_cast<std::size_t>(channels->entries[c].name.length));
    }
    return header;
}

Image read_exr(const std::filesystem::path& file, const ImageLimits& limits) {
    check_image_header(file, read_exr_header(file), limits);
    Imf::InputFile in(file.c_str(), 0);
    const Imath::Box2i window = in.header().dataWindow();
    Image image =
        Image::uninitialized(window.max.x - window.min.x + 1, window.max.y - window.min.y + 1);
    in.setFrameBuffer(rgb_frame_buffer(image.pixels.data(), window));
    in.readPixels(window.min.y, window.max.y);
    return image;
}

struct PngWrite {
    png_structp png = nullptr;
    png_infop info = nullptr;
    std::string bytes;
    std::string error;
    ~PngWrite() { png_destroy_write_struct(&png, &info); }
};

struct PngRead {
    png_structp png = nullptr;
    png_infop info = nullptr;
    std::string_view bytes;
    std::size_t offset = 0;
    std::string error;
    ~PngRead() { png_destroy_read_struct(&png, &info, nullptr); }
};

template <typename State>
void on_png_error(png_structp png, png_const_charp message) {
    static_cast<State*>(png_get_error_ptr(png))->error = message;
    png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp: the callers below set every C++ object up before setjmp.
bool encode_png(PngWrite& w, int width, int height, const std::vector<png_bytep>& rows,
                std::vector<png_text>& text) {
    if (setjmp(png_jmpbuf(w.png))) return false;
    png_set_write_fn(
        w.png, &w,
        [](png_structp png, png_bytep data, png_size_t n) {
            static_cast<PngWrite*>(png_get_io_ptr(png))
                ->bytes.append(reinterpret_cast<const char*>(data), n);
        },
        nullptr);
    png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
                 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (!text.empty()) png_set_text(w.png, w.info, text.data(), static_cast<int>(text.size()));
    png_write_info(w.png, w.info);
    png_write_image(w.png, const_cast<png_bytepp>(rows.data()));
    png_write_end(w.png, nullptr);
    return true;
}

// Decodes into `samples` (8- or 16-bit RGB, native byte order) once `accept` has seen the IHDR's
// size; false on a libpng error.
bool decode_png(PngRead& r, std::vector<unsigned char>& samples, std::vector<png_bytep>& rows,
                png_uint_32& width, png_uint_32& height, int& depth, int& color_type,
                const std::function<void(png_uint_32, png_uint_32)>& accept) {
    if (setjmp(png_jmpbuf(r.png))) return false;
    png_set_read_fn(r.png, &r, [](png_structp png, png_bytep data, png_size_t n) {
        auto* self = static_cast<PngRead*>(png_get_io_ptr(png));
        if (self->bytes.size() - self->offset < n) png_error(png, "truncated file");
        std::copy_n(self->bytes.data() + self->offset, n, data);
        self->offset += n;
    });
    png_read_info(r.png, r.info);
    width = png_get_image_width(r.png, r.info);
    height = png_get_image_height(r.png, r.info);
    depth = png_get_bit_depth(r.png, r.info);
    color_type = png_get_color_type(r.png, r.info);
    if (color_type != PNG_COLOR_TYPE_RGB || (depth != 8 && depth != 16)) return true;
    accept(width, height);  // may throw: every object here unwinds normally
    if (depth == 16) png_set_swap(r.png);
    png_read_update_info(r.png, r.info);
    const std::size_t row_bytes = png_get_rowbytes(r.png, r.info);
    samples.resize(row_bytes * height);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y) rows[y] = samples.data() + y * row_bytes;
    png_read_image(r.png, rows.data());
    png_read_end(r.png, nullptr);
    return true;
}

Image read_png(const std::filesystem::path& file, const ImageLimits& limits) {
    const std::string bytes = read_file_bytes(file);
    PngRead r;
    r.bytes = bytes;
    r.png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, &r, on_png_error<PngRead>, on_png_warning);
    if (r.png) r.info = png_create_info_struct(r.png);
    if (!r.info) throw std::runtime_error(file.string() + ": cannot read image: out of memory");
    std::vector<unsigned char> samples;
    std::vector<png_bytep> rows;
    png_uint_32 width = 0, height = 0;
    int depth = 0, color_type = 0;
    const auto accept = [&](png_uint_32 w, png_uint_32 h) {
        const ImageWindow window{0, 0, w, h};
        check_image_header(file, {window, window, {"R", "G", "B"}}, limits);
    };
    if (!decode_png(r, samples, rows, width, height, depth, color_type, accept)) {
        throw std::runtime_error(file.string() + ": cannot read image: " + r.error);
    }
    if (color_type != PNG_COLOR_TYPE_RGB || (depth != 8 && depth != 16)) {
        throw std::runtime_error(
            file.string() + ": expected an 8- or 16-bit RGB PNG, got colour type " +
            std::to_string(color_type) + " at " + std::to_string(depth) + " bits");
    }
    Image image = Image::uninitialized(static_cast<int>(width), static_cast<int>(height));
    // OpenImageIO's integer-to-float conversion: v · (1 / max).
    if (depth == 8) {
        OIIO::convert_type<uint8_t, float>(samples.data(), image.pixels.data(),
                                           image.pixels.size());
    } else {
        OIIO::convert_type<uint16_t, float>(reinterpret_cast<const uint16_t*>(samples.data()),
                                            image.pixels.data(), image.pixels.size());
    }
    return image;
}

// The format is the file's, by its signature, as OpenImageIO finds it whatever the name.
bool is_png(const std::filesystem::path& file) {
    unsigned char signature[8] = {};
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return false;  // the EXR reader names the error
    const std::size_t n = std::fread(signature, 1, sizeof signature, f);
    std::fclose(f);
    return n == sizeof signature && png_sig_cmp(signature, 0, sizeof signature) == 0;
}

}  // namespace

bool writable_image_extension(const std::filesystem::path& file) {
    const std::string ext = lower_extension(file);
    return ext == ".exr" || ext == ".png";
}

std::string png_bytes(const Image& image, PngValues values, const ImageMetadata& metadata) {
    std::vector<float> encoded(image.pixels.begin(), image.pixels.end());
    if (values == PngValues::kSrgb) {
        // OpenImageIO's colorconvert("linear", "sRGB"), pixel by pixel as it applies it.
        for (std::size_t i = 0; i < encoded.size(); i += 3) {
            OIIO::simd::vfloat4 rgb;
            rgb.load(&encoded[i], 3);
            OIIO::linear_to_sRGB(rgb).store(&encoded[i], 3);
        }
    }
    std::vector<unsigned char> samples(encoded.size());
    OIIO::convert_type<float, uint8_t>(encoded.data(), samples.data(), encoded.size());
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        rows[static_cast<std::size_t>(y)] =
            samples.data() +
            static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 3;
    }
    std::vector<png_text> text;
    for (const auto& [key, value] : metadata) {
        png_text t{};
        t.compression = PNG_TEXT_COMPRESSION_NONE;
        t.key = const_cast<char*>(key.c_str());
        t.text = const_cast<char*>(value.c_str());
        t.text_length = value.size();
        text.push_back(t);
    }
    PngWrite w;
    w.png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &w, on_png_error<PngWrite>, on_png_warning);
    if (w.png) w.info = png_create_info_struct(w.png);
    if (!w.info || !encode_png(w, image.width, image.height, rows, text)) {
        throw std::runtime_error("cannot encode a PNG: " +
                                 (w.error.empty() ? "out of memory" : w.error));
    }
    return std::move(w.bytes);
}

void write_image(const Image& image, const std::filesystem::path& file,
                 const ImageMetadata& metadata, const ImageWriteOptions& options) {
    const std::string ext = lower_extension(file);
    if (ext == ".png") {
        std::string bytes;
        try {
            bytes = png_bytes(image, options.png, metadata);
        } catch (const std::exception& e) {
            throw std::runtime_error(file.string() + ": " + e.what());
        }
        write_text_file(file, bytes);
        return;
    }
    if (ext != ".exr") {
        throw std::invalid_argument(file.string() + ": cannot write '" + ext +
                                    "' images; expected .exr or .png");
    }
    const auto tmp = temporary_sibling(file);
    try {
        write_exr(image, tmp, metadata, options.exr);
    } catch (const std::exception& e) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(file.string() + ": cannot write: " + e.what());
    }
    commit_file(tmp, file);
}

Image read_image(const std::filesystem::path& file, const ImageLimits& limits) {
    Image image;
    try {
        require_regular_file(file);
        image = is_png(file) ? read_png(file, limits) : read_exr(file, limits);
    } catch (const std::exception& e) {
        const std::string what = e.what();
        if (what.rfind(file.string(), 0) == 0) throw;
        throw std::runtime_error(file.string() + ": cannot read image: " + what);
    }
    if (limits.finite) require_finite_pixels(file, image);
    return image;
}

ImageMetadata read_exr_metadata(const std::filesystem::path& file) {
    ImageMetadata metadata;
    try {
        require_regular_file(file);
        const Imf::InputFile in(file.c_str(), 1);
        for (auto it = in.header().begin(); it != in.header().end(); ++it) {
            if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) {
                metadata[it.name()] = text->value();
            }
        }
    } catch (const std::exception& e) {
        throw std::runtime_error(file.string() + ": " + e.what());
    }
    return metadata;
}

}  // namespace cc
