/* passes.h — the driver↔SDL protocol, written once. iris tells each POV-Ray pass what it is
 * with Declare=Iris__Pass_Kind=K; iris.inc reads K by the names Iris__Kind_Scene...,
 * which tablegen writes into every table set's iris_bands.inc from this list. Preview is
 * no pass of iris's: a plain povray run, which gives no kind. */
#ifndef IRIS_PASSES_H
#define IRIS_PASSES_H

/* X(NAME, K, SDL): the kind, its number, its name in SDL after Iris__Kind_ */
#define IRIS_PASS_KINDS(X)                                                                                             \
    X(PREVIEW, -1, "Preview")                                                                                          \
    X(SCENE, 0, "Scene")                                                                                               \
    X(GREY, 1, "Grey")                                                                                                 \
    X(BANDS, 2, "Bands")                                                                                               \
    X(BASE, 3, "Base")                                                                                                 \
    X(LIGHT, 4, "Light")

#define IRIS_KIND_ENUM_(name, k, sdl) IRIS_KIND_##name = k,
enum { IRIS_PASS_KINDS(IRIS_KIND_ENUM_) };
#undef IRIS_KIND_ENUM_

#define IRIS_SDL_PASS_KIND "Iris__Pass_Kind"  /* Declare=Iris__Pass_Kind=K */
#define IRIS_SDL_KIND_PREFIX "Iris__Kind_"     /* #declare Iris__Kind_Scene = 0; */

#endif
