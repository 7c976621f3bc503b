/** How many steps the "Why √3 and 2 − √3?" panel has (the link's step=1…WHY_STEPS). */
export const WHY_STEPS = 4;
