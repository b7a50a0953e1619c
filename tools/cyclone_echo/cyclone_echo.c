/* cyclone_echo: a subscriber built with Eclipse Cyclone DDS (not Fast DDS) on the types that
 * Cyclone's idlc generates from the project's idl/*.idl, for the interoperability test and as
 * an example of a user's own DDS tool. Prints ObjectSpec or ModalState samples as JSON lines
 * with the field names of `dsim echo`.
 *
 * Usage: cyclone_echo TOPIC DOMAIN COUNT TIMEOUT_S
 *   TOPIC: ModalState | ObjectSpec. Exits 0 once COUNT samples were printed, 1 on timeout,
 *   2 on bad arguments. QoS as idl/dsim_qos.xml has it for these topics: reliable,
 *   transient-local, keep-last 1 per object. The network is Cyclone's own configuration
 *   (CYCLONEDDS_URI). */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <dds/dds.h>

#include "ModalState.h"
#include "ObjectSpec.h"

static void print_floats(const char* name, const float* v, int n) {
  printf("\"%s\":[", name);
  for (int i = 0; i < n; ++i) printf("%s%.9g", i ? "," : "", (double)v[i]);
  printf("]");
}

static void print_doubles(const char* name, const double* v, int n) {
  printf("\"%s\":[", name);
  for (int i = 0; i < n; ++i) printf("%s%.17g", i ? "," : "", v[i]);
  printf("]");
}

static void print_state(const dsim_ModalState* s) {
  printf("{\"object_id\":%" PRIu32 ",\"owner_node\":%" PRIu32 ",\"step\":%" PRIu64 ",\"epoch\":%" PRIu32 ",",
         s->object_id, s->owner_node, s->step, s->epoch);
  print_floats("p_WB", s->p_WB, 3);
  printf(",");
  print_floats("q_WB", s->q_WB, 4);
  printf(",");
  print_floats("v_WB", s->v_WB, 3);
  printf(",");
  print_floats("w_WB", s->w_WB, 3);
  printf(",");
  print_floats("modes", s->modes, 12);
  printf("}\n");
}

static void print_spec(const dsim_ObjectSpec* s) {
  printf("{\"object_id\":%" PRIu32 ",", s->object_id);
  print_doubles("size", s->size, 3);
  printf(",");
  print_doubles("exponents", s->exponents, 2);
  printf(",\"density\":%.17g,\"youngs_modulus\":%.17g,\"poisson_ratio\":%.17g,\"mode_count\":%" PRIu32
         ",\"is_fixed\":%s}\n",
         s->density, s->youngs_modulus, s->poisson_ratio, s->mode_count, s->is_fixed ? "true" : "false");
}

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: cyclone_echo ModalState|ObjectSpec DOMAIN COUNT TIMEOUT_S\n");
    return 2;
  }
  const char* topic_name = argv[1];
  char* end = NULL;
  errno = 0;
  const long domain = strtol(argv[2], &end, 10);
  if (errno || *end || domain < 0 || domain > 232) {
    fprintf(stderr, "cyclone_echo: DOMAIN must be 0..232, got '%s'\n", argv[2]);
    return 2;
  }
  const long count = strtol(argv[3], &end, 10);
  if (*end || count < 1) {
    fprintf(stderr, "cyclone_echo: COUNT must be >= 1, got '%s'\n", argv[3]);
    return 2;
  }
  const double timeout_s = strtod(argv[4], &end);
  if (*end || !(timeout_s > 0)) {
    fprintf(stderr, "cyclone_echo: TIMEOUT_S must be > 0, got '%s'\n", argv[4]);
    return 2;
  }
  const dds_topic_descriptor_t* desc = NULL;
  const int is_state = strcmp(topic_name, "ModalState") == 0;
  if (is_state) {
    desc = &dsim_ModalState_desc;
  } else if (strcmp(topic_name, "ObjectSpec") == 0) {
    desc = &dsim_ObjectSpec_desc;
  } else {
    fprintf(stderr, "cyclone_echo: TOPIC must be ModalState or ObjectSpec, got '%s'\n", topic_name);
    return 2;
  }
  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_echo: dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const dds_entity_t topic = dds_create_topic(participant, desc, topic_name, NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (topic < 0 || reader < 0) {
    fprintf(stderr, "cyclone_echo: creating the reader failed: %s\n", dds_strretcode(-(topic < 0 ? topic : reader)));
    dds_delete(participant);
    return 1;
  }
  dsim_ModalState state;
  dsim_ObjectSpec spec;
  void* samples[1] = {is_state ? (void*)&state : (void*)&spec};
  dds_sample_info_t info[1];
  long printed = 0;
  const dds_time_t deadline = dds_time() + (dds_duration_t)(timeout_s * 1e9);
  while (printed < count && dds_time() < deadline) {
    const int n = dds_take(reader, samples, info, 1, 1);
    if (n < 0) {
      fprintf(stderr, "cyclone_echo: dds_take: %s\n", dds_strretcode(-n));
      break;
    }
    if (n == 0) {
      dds_sleepfor(DDS_MSECS(2));
      continue;
    }
    if (!info[0].valid_data) continue;
    if (is_state) {
      print_state(&state);
    } else {
      print_spec(&spec);
    }
    ++printed;
  }
  fflush(stdout);
  dds_delete(participant);
  if (printed < count) {
    fprintf(stderr, "cyclone_echo: %ld of %ld samples of %s before the timeout\n", printed, count, topic_name);
    return 1;
  }
  return 0;
}
