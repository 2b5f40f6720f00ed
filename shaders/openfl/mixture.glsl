// OpenFL standard library: material compositions (MaterialComposition).
// Sparse (slot, amount) pairs, because a voxel holds at most 16 of the
// world's 64 materials (thesis §6.1) and a dense 64-float array per
// invocation would spill registers. Slots are palette slots 1..64 as in
// core/engine/mixture.h; 0 is void.
#ifndef OFL_MIXTURE_GLSL
#define OFL_MIXTURE_GLSL

const int OFL_MAX_MIXTURE = 16;

struct OflMixture {
  uint slots[OFL_MAX_MIXTURE];
  float amounts[OFL_MAX_MIXTURE];
  int count;
  bool overflow;
};

OflMixture ofl_mixture_empty() {
  OflMixture m;
  for (int i = 0; i < OFL_MAX_MIXTURE; ++i) {
    m.slots[i] = 0u;
    m.amounts[i] = 0.0;
  }
  m.count = 0;
  m.overflow = false;
  return m;
}

// Index of slot in m, appending it with amount 0 when absent; -1 when the
// composition is full (and then overflow is recorded for the engine to report).
int oflp_mixture_entry(inout OflMixture m, uint slot) {
  for (int i = 0; i < m.count; ++i)
    if (m.slots[i] == slot) return i;
  if (m.count == OFL_MAX_MIXTURE) {
    m.overflow = true;
    return -1;
  }
  m.slots[m.count] = slot;
  m.amounts[m.count] = 0.0;
  return m.count++;
}

void ofl_mixture_set(inout OflMixture m, uint slot, float amount) {
  int i = oflp_mixture_entry(m, slot);
  if (i >= 0) m.amounts[i] = amount;
}

void ofl_mixture_add(inout OflMixture m, uint slot, float amount) {
  int i = oflp_mixture_entry(m, slot);
  if (i >= 0) m.amounts[i] += amount;
}

OflMixture ofl_mixture_single(uint slot) {
  OflMixture m = ofl_mixture_empty();
  ofl_mixture_set(m, slot, 1.0);
  return m;
}

void ofl_mixture_scale(inout OflMixture m, float factor) {
  for (int i = 0; i < m.count; ++i) m.amounts[i] *= factor;
}

float ofl_mixture_total(OflMixture m) {
  float total = 0.0;
  for (int i = 0; i < m.count; ++i) total += max(m.amounts[i], 0.0);
  return total;
}

float ofl_mixture_get(OflMixture m, uint slot) {
  for (int i = 0; i < m.count; ++i)
    if (m.slots[i] == slot) return m.amounts[i];
  return 0.0;
}

// The voxel must be completely filled (thesis §6.1): positive amounts are
// scaled to sum to 1, the rest dropped; nothing positive means void.
void ofl_mixture_normalize(inout OflMixture m) {
  float total = ofl_mixture_total(m);
  int kept = 0;
  for (int i = 0; i < m.count; ++i) {
    if (m.amounts[i] > 0.0) {
      m.slots[kept] = m.slots[i];
      m.amounts[kept] = m.amounts[i] / total;
      ++kept;
    }
  }
  m.count = kept;
}

OflMixture ofl_mixture_blend(OflMixture a, OflMixture b, float t) {
  OflMixture m = a;
  ofl_mixture_scale(m, 1.0 - t);
  for (int i = 0; i < b.count; ++i) ofl_mixture_add(m, b.slots[i], t * b.amounts[i]);
  m.overflow = m.overflow || b.overflow;
  return m;
}

#endif
