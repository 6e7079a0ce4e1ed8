/* Reading a fuzzer's input as a stream of typed values, shared by the
 * libFuzzer targets. Past the end every value is zero, so that each input,
 * however short, is a complete test case. */
#ifndef FM_FUZZ_INPUT_H
#define FM_FUZZ_INPUT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct fuzz_input {
  const uint8_t *data;
  size_t size, at;
} fuzz_input;

static inline fuzz_input fuzz_input_of(const uint8_t *data, size_t size)
{
  fuzz_input in;
  in.data = data;
  in.size = size;
  in.at = 0;
  return in;
}

static inline size_t fuzz_left(const fuzz_input *in)
{
  return in->size - in->at;
}

static inline void fuzz_take(fuzz_input *in, void *out, size_t size)
{
  size_t have = fuzz_left(in) < size ? fuzz_left(in) : size;
  memset(out, 0, size);
  memcpy(out, in->data + in->at, have);
  in->at += have;
}

static inline unsigned fuzz_byte(fuzz_input *in)
{
  uint8_t b;
  fuzz_take(in, &b, 1);
  return b;
}

static inline unsigned fuzz_u16(fuzz_input *in)
{
  unsigned low = fuzz_byte(in);
  return low | fuzz_byte(in) << 8;
}

/* Any bit pattern: NaN, infinities, subnormals and huge values included. */
static inline double fuzz_double(fuzz_input *in)
{
  double v;
  fuzz_take(in, &v, sizeof v);
  return v;
}

static inline long long fuzz_int(fuzz_input *in)
{
  int64_t v;
  fuzz_take(in, &v, sizeof v);
  return (long long)v;
}

/* A NUL-terminated copy of the next bytes up to a NUL or the end (at most
 * size - 1 of them) into buf. */
static inline void fuzz_string(fuzz_input *in, char *buf, size_t size)
{
  size_t k = 0;
  while (k + 1 < size && fuzz_left(in) > 0) {
    char c = (char)in->data[in->at++];
    if (c == '\0')
      break;
    buf[k++] = c;
  }
  buf[k] = '\0';
}

/* A violated invariant: reported as a crash, with the reason. */
#define FUZZ_ASSERT(cond)                                                  \
  do {                                                                     \
    if (!(cond)) {                                                         \
      fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, \
              #cond);                                                      \
      abort();                                                             \
    }                                                                      \
  } while (0)

#endif /* FM_FUZZ_INPUT_H */
