// image_io.cpp — OpenImageIO behind image_io.h. The only C++ in Iris.
#include "image_io.h"

#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

using namespace OIIO;

static int fail(char *err, size_t errlen, const std::string &what)
{
    std::string one = what;
    for (char &c : one)
        if (c == '\n')
            c = ' ';
    std::snprintf(err, errlen, "%s", one.c_str());
    return -1;
}

extern "C" int image_read(const char *path, Image *img, char *err, size_t errlen)
{
    std::memset(img, 0, sizeof *img);
    auto in = ImageInput::open(path);
    if (!in)
        return fail(err, errlen, std::string("cannot read '") + path + "': " + OIIO::geterror());
    const ImageSpec &spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1)
        return fail(err, errlen, std::string("'") + path + "' is not a 2-D image");
    size_t n = (size_t)spec.width * (size_t)spec.height * (size_t)spec.nchannels;
    float *px = (float *)std::malloc(n * sizeof(float));
    if (!px)
        return fail(err, errlen, std::string("out of memory reading '") + path + "'");
    if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, px)) {
        std::free(px);
        return fail(err, errlen, std::string("cannot read the pixels of '") + path + "' (truncated?): " +
                                     in->geterror());
    }
    in->close();
    img->width = spec.width;
    img->height = spec.height;
    img->channels = spec.nchannels;
    img->pixels = px;
    return 0;
}

extern "C" void image_free(Image *img)
{
    std::free(img->pixels);
    std::memset(img, 0, sizeof *img);
}

static bool is_exr(const char *path)
{
    size_t n = std::strlen(path);
    return n >= 4 && std::strcmp(path + n - 4, ".exr") == 0;
}

/* Free space on the disk holding path, for a message. */
static std::string free_space(const char *path)
{
    struct statvfs st;
    std::string dir(path);
    size_t slash = dir.rfind('/');
    dir = slash == std::string::npos ? "." : dir.substr(0, slash + 1);
    if (statvfs(dir.c_str(), &st) != 0)
        return "";
    char buf[96];
    std::snprintf(buf, sizeof buf, "; %.1f MiB free on its disk", (double)st.f_bavail * st.f_frsize / 1048576.0);
    return buf;
}

/* What a writer did not report (OpenImageIO's PNG writer takes a full disk silently): the
 * file, flushed to its disk and read back whole, is the image, or the write failed. */
static int verify_written(const char *path, const Image *img, char *err, size_t errlen)
{
    int fd = open(path, O_RDONLY);
    if (fd < 0 || fsync(fd) != 0) {
        int e = errno;
        if (fd >= 0)
            close(fd);
        return fail(err, errlen, std::string("cannot write '") + path + "': " + std::strerror(e) + free_space(path));
    }
    close(fd);
    Image back;
    char why[1024];
    if (image_read(path, &back, why, sizeof why) != 0)
        return fail(err, errlen, std::string("cannot write '") + path + "': it does not read back whole (" + why +
                                     ")" + free_space(path));
    bool same = back.width == img->width && back.height == img->height && back.channels == img->channels;
    image_free(&back);
    if (!same)
        return fail(err, errlen, std::string("cannot write '") + path + "': it reads back at another size");
    return 0;
}

/* The channels' names when the attribute iris:channel_names lists them ("R,G,B,S1.R,…"). */
static std::vector<std::string> channel_names(const ImageAttribute *attrs, int nattrs)
{
    std::vector<std::string> names;
    for (int k = 0; k < nattrs; k++) {
        if (std::strcmp(attrs[k].name, "iris:channel_names") != 0)
            continue;
        std::string all = attrs[k].value, item;
        for (size_t i = 0; i <= all.size(); i++) {
            if (i == all.size() || all[i] == ',') {
                names.push_back(item);
                item.clear();
            } else {
                item += all[i];
            }
        }
    }
    return names;
}

extern "C" int image_write(const char *path, const Image *img, const ImageAttribute *attrs,
                           int nattrs, char *err, size_t errlen)
{
    auto out = ImageOutput::create(path);
    if (!out)
        return fail(err, errlen, std::string("cannot write '") + path + "': " + OIIO::geterror());
    ImageSpec spec(img->width, img->height, img->channels, is_exr(path) ? TypeDesc::HALF : TypeDesc::UINT8);
    std::vector<std::string> named = channel_names(attrs, nattrs);
    if ((int)named.size() == img->channels) {
        spec.channelnames = named;
        spec.alpha_channel = -1;
    } else if (img->channels == 3) {
        spec.channelnames = { "R", "G", "B" };
    } else {
        /* EXR stores channels sorted by name: zero-padded names keep them in order, and
         * none of them is taken for alpha. */
        spec.channelnames.clear();
        spec.alpha_channel = -1;
        for (int c = 0; c < img->channels; c++) {
            char name[16];
            std::snprintf(name, sizeof name, "band%03d", c);
            spec.channelnames.push_back(name);
        }
    }
    for (int k = 0; k < nattrs; k++)
        spec.attribute(attrs[k].name, attrs[k].value);
    if (is_exr(path))
        spec.attribute("compression", "zip");
    if (!out->open(path, spec) || !out->write_image(TypeDesc::FLOAT, img->pixels) || !out->close())
        return fail(err, errlen, std::string("cannot write '") + path + "': " + out->geterror());
    out.reset();
    return verify_written(path, img, err, errlen);
}
