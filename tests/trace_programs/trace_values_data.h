/* The exact values tests/trace_programs/trace_values.c passes to GL, shared with tests/test_trace_capture.cpp,
 * which asserts that lampa's trace reader gives back these bit patterns. C and C++. */
#ifndef LAMPA_TRACE_VALUES_DATA_H
#define LAMPA_TRACE_VALUES_DATA_H

/* glColor3f: the float just below 0.5 (draws 127, where 0.5 draws 128), a denormal, 1/3. */
static const float kColor[3] = {0.49999997f, 1.0e-40f, 0.333333343f};
/* glLightfv(GL_LIGHT0, GL_POSITION): negative zero, the largest float, the smallest normal, a value 7 digits lose. */
static const float kLightPosition[4] = {-0.0f, 3.40282347e+38f, 1.17549435e-38f, 0.100000001f};
/* glMaterialfv(GL_FRONT, GL_DIFFUSE). */
static const float kMaterialDiffuse[4] = {0.8f, 0.123456791f, 0.99999994f, 1.0f};
/* glMultMatrixd: doubles that 16 digits do not round-trip, a denormal, negative zero. */
static const double kMatrix[16] = {0.1, 1.0 / 3.0, 3.141592653589793, -0.0,
                                   4.9406564584124654e-324, 1.0000000000000002, 2.0 / 3.0, 1e300,
                                   0.30000000000000004, -1.7976931348623157e308, 0.2, 0.7,
                                   123456789.123456789, 0.0, 5e-324, 1.0};
/* glLightf(GL_LIGHT1, GL_SPOT_EXPONENT). */
static const float kSpotExponent = 0.49999997f;
/* The name the program looks up with glXGetProcAddressARB (a string argument). */
static const char kProcName[] = "glMultMatrixd";
static const int kFrames = 3;

#endif
