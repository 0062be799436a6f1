// Contour edge detection rules of the paper's section 4.1 (figures 3 and 4),
// shared by the C++ reference and the GLSL passes.
//
// A 2x2 block of shadow-map samples in its local frame: origin at the block
// centre, sample k's centre at S[k] = 0 (-1,-1), 1 (1,-1), 2 (1,1), 3 (-1,1)
// (counter-clockwise; one local unit is half a texel). The 4-bit mask m has
// bit k set when sample k occludes. Rule m gives the number of edges (0, 1,
// 2), and the first edge's end points A -> B as linear functions of t:
//   A = (ax + axt t, ay + ayt t), held by sample ha (whose depth it takes),
//   B = (bx + bxt t, by + byt t), held by sample hb.
// An end point lies on the border between an occluder o and a background
// sample b: (o + b)/2 + t (o - b)/2, so t = 0 joins sample borders, t = 1 the
// occluder centres and t = -1 the background centres. Edges are oriented with
// the occluder on their right, which section 4.2's radial integration needs.
// The second edge of the two saddle cases (0x5, 0xA) is the first one by
// central symmetry: coordinates negated, holders + 2 (mod 4).
// Generated from the rule above and checked by tests/cpp/contour_test.cpp.
//
// ASSM_RULE(count, ax, axt, ay, ayt, ha, bx, bxt, by, byt, hb)
#define ASSM_CONTOUR_RULES \
  ASSM_RULE(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)      /* 0x0 */ \
  ASSM_RULE(1, -1, 0, 0, -1, 0, 0, -1, -1, 0, 0)  /* 0x1 */ \
  ASSM_RULE(1, 0, 1, -1, 0, 1, 1, 0, 0, -1, 1)    /* 0x2 */ \
  ASSM_RULE(1, -1, 0, 0, -1, 0, 1, 0, 0, -1, 1)   /* 0x3 */ \
  ASSM_RULE(1, 1, 0, 0, 1, 2, 0, 1, 1, 0, 2)      /* 0x4 */ \
  ASSM_RULE(2, -1, 0, 0, -1, 0, 0, -1, -1, 0, 0)  /* 0x5 */ \
  ASSM_RULE(1, 0, 1, -1, 0, 1, 0, 1, 1, 0, 2)     /* 0x6 */ \
  ASSM_RULE(1, -1, 0, 0, -1, 0, 0, 1, 1, 0, 2)    /* 0x7 */ \
  ASSM_RULE(1, 0, -1, 1, 0, 3, -1, 0, 0, 1, 3)    /* 0x8 */ \
  ASSM_RULE(1, 0, -1, 1, 0, 3, 0, -1, -1, 0, 0)   /* 0x9 */ \
  ASSM_RULE(2, 0, 1, -1, 0, 1, 1, 0, 0, -1, 1)    /* 0xA */ \
  ASSM_RULE(1, 0, -1, 1, 0, 3, 1, 0, 0, -1, 1)    /* 0xB */ \
  ASSM_RULE(1, 1, 0, 0, 1, 2, -1, 0, 0, 1, 3)     /* 0xC */ \
  ASSM_RULE(1, 1, 0, 0, 1, 2, 0, -1, -1, 0, 0)    /* 0xD */ \
  ASSM_RULE(1, 0, 1, -1, 0, 1, -1, 0, 0, 1, 3)    /* 0xE */ \
  ASSM_RULE(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0)      /* 0xF */

#define ASSM_RULE_SIZE 11
