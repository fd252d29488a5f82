/* defaults.h — defaults more than one program holds, each written once. */
#ifndef IRIS_DEFAULTS_H
#define IRIS_DEFAULTS_H

/* The bands' spacing and width, nm: tablegen's --step, iris's STEP; the table set made at
 * it is the default set (build/tables, share/iris/tables). */
#define IRIS_STEP_NM 15
#define IRIS_STR_(x) #x
#define IRIS_STR(x) IRIS_STR_(x)
#define IRIS_STEP_NM_TEXT IRIS_STR(IRIS_STEP_NM) /* "15" */

#endif
