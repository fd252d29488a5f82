// image_io.cpp — OpenImageIO behind image_io.h. The only C++ in Iris.
#include "image_io.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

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

extern "C" int image_write(const char *path, const Image *img, const ImageAttribute *attrs,
                           int nattrs, char *err, size_t errlen)
{
    auto out = ImageOutput::create(path);
    if (!out)
        return fail(err, errlen, std::string("cannot write '") + path + "': " + OIIO::geterror());
    ImageSpec spec(img->width, img->height, img->channels, is_exr(path) ? TypeDesc::HALF : TypeDesc::UINT8);
    if (img->channels == 3) {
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
    return 0;
}
