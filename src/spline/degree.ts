import { SplineError, showValue } from './errors.ts';

/**
 * The degrees of the uniform and non-uniform B-splines beyond the paper's cubic (issue 27). The
 * paper's own curve is degree 3 with its ends; every other degree goes through interpolate.ts.
 */
export type Degree = 2 | 3 | 4 | 5;

/** The degrees, lowest first. */
export const DEGREES: readonly Degree[] = [2, 3, 4, 5];

/** Throws unless `degree` is one of DEGREES. */
export function assertDegree(degree: unknown): asserts degree is Degree {
  if (!DEGREES.includes(degree as Degree))
    throw new SplineError('degree', 'an integer from 2 to 5', showValue(degree));
}

/**
 * How a closed curve of even degree places its knots: `mid`, at every mid-point between
 * neighbouring parameters (the B-splines centred on the knots: cardinal, circulant when uniform);
 * `scipy`, as scipy's `make_interp_spline(…, bc_type="periodic")` does, with P_0's own parameter
 * a knot instead of the closing interval's mid-point. Odd degrees have their knots at the
 * parameters either way.
 */
export type Seam = 'mid' | 'scipy';

/** The seams, the default first. */
export const SEAMS: readonly Seam[] = ['mid', 'scipy'];
