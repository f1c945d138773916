/* frf: the frequency response of a linearised machine (issue 17, item 4).
 *
 * About an operating point the machine is x' = A x + b u, y = C x: A its state Jacobian, b the
 * column through which an input u (an added head torque) enters, C the rows that read outputs
 * (element torques, mesh forces, the motors' torques) off the state. The response at angular
 * frequency w is H(jw) = C (jw I - A)^-1 b, one complex number per output: |H| the amplitude
 * of the output per unit amplitude of a sinusoidal input, arg H its phase lead. Each frequency
 * is one LU solve of the complex system (LAPACK zgesv); the rigid-body mode makes A singular,
 * so w = 0 is refused and the lowest useful frequency is any w > 0.
 */
#ifndef CUTDRIVE_FRF_H
#define CUTDRIVE_FRF_H

#include <complex.h>
#include <stddef.h>

/* h[i * n_out + o] = H_o(j 2 pi freq_Hz[i]) for the Jacobian jac (n x n, column-major, leading
 * dimension ld), the input column b (n) and the output matrix c (n_out x n, column-major:
 * c[k * n_out + o] = d output_o / d state_k). Every
 * frequency must be > 0. 0, or -1 with a message (memory, a singular system at a frequency:
 * an undamped mode exactly there). */
int cd_frf(const double *jac, int n, int ld, const double *b, const double *c, int n_out, const double *freq_Hz,
           int n_freq, double complex *h, char *err, size_t errlen);

#endif
