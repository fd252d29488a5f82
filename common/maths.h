/* maths.h — the constants every Iris program uses, defined once. */
#ifndef IRIS_MATHS_H
#define IRIS_MATHS_H

#define PI 3.14159265358979323846

#endif
