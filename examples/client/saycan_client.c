/* A client of the saycan service in plain C, with nothing but the types idlc generates from
 * idl/saycan.idl and the Cyclone DDS C API: it sends one instruction, prints each step's
 * chosen skill as its score table arrives, then the final status.
 *
 *   saycan_client [-d DOMAIN] [-r ROBOT_ID] "bring me a snack"
 *
 * Exit status: 0 SUCCEEDED, 1 FAILED or CANCELED, 2 REJECTED, no service or a usage error.
 *
 * On a DDS Security domain it joins with the identity CYCLONEDDS_URI gives it (the DIR/NAME.xml
 * that `saycan security add` writes); unlike saycan's own clients it does not check that a
 * status's writer may speak for the robot the status names. */
#include "idl/saycan.h"

#include <dds/dds.h>

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* The service's QoS (see service/topics.hpp): commands reliable and volatile, nothing dropped;
 * statuses and score tables reliable and transient-local, so that what was published before
 * this client matched still reaches it. */
static dds_qos_t* command_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  return qos;
}

static dds_qos_t* state_qos(int32_t depth) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  return qos;
}

static dds_entity_t checked(dds_entity_t entity, const char* what) {
  if (entity < 0) {
    fprintf(stderr, "saycan_client: %s: %s\n", what, dds_strretcode(entity));
    exit(2);
  }
  return entity;
}

/* A random (version 4) UUID. */
static void new_request_id(char out[37]) {
  unsigned char b[16];
  for (int i = 0; i < 16; ++i) b[i] = (unsigned char)(rand() & 0xFF);
  b[6] = (unsigned char)((b[6] & 0x0F) | 0x40);
  b[8] = (unsigned char)((b[8] & 0x3F) | 0x80);
  snprintf(out, 37, "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", b[0], b[1], b[2], b[3],
           b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], b[12], b[13], b[14], b[15]);
}

int main(int argc, char** argv) {
  dds_domainid_t domain = DDS_DOMAIN_DEFAULT;
  const char* robot_id = "robot";
  int opt;
  while ((opt = getopt(argc, argv, "d:r:")) != -1) {
    if (opt == 'd') domain = (dds_domainid_t)atoi(optarg);
    else if (opt == 'r') robot_id = optarg;
    else break;
  }
  if (optind != argc - 1) {
    fprintf(stderr, "usage: saycan_client [-d DOMAIN] [-r ROBOT_ID] \"INSTRUCTION\"\n");
    return 2;
  }
  srand((unsigned)time(NULL) ^ (unsigned)getpid());

  dds_entity_t participant = checked(dds_create_participant(domain, NULL, NULL), "cannot join the DDS domain");
  dds_qos_t* commands = command_qos();
  dds_qos_t* statuses = state_qos(32);
  dds_qos_t* tables = state_qos(64);
  dds_entity_t instruction_topic = checked(
      dds_create_topic(participant, &saycan_msg_dds__Instruction__desc, "rt/saycan/instruction", commands, NULL),
      "topic");
  dds_entity_t status_topic = checked(
      dds_create_topic(participant, &saycan_msg_dds__Status__desc, "rt/saycan/status", statuses, NULL), "topic");
  dds_entity_t table_topic = checked(
      dds_create_topic(participant, &saycan_msg_dds__ScoreTable__desc, "rt/saycan/score_table", tables, NULL), "topic");
  dds_entity_t writer = checked(dds_create_writer(participant, instruction_topic, commands, NULL), "writer");
  /* Every partition: a service on a DDS Security domain publishes in its robot's own. */
  dds_qos_t* every_partition = dds_create_qos();
  dds_qset_partition1(every_partition, "*");
  dds_entity_t subscriber = checked(dds_create_subscriber(participant, every_partition, NULL), "subscriber");
  dds_delete_qos(every_partition);
  dds_entity_t status_reader = checked(dds_create_reader(subscriber, status_topic, statuses, NULL), "reader");
  dds_entity_t table_reader = checked(dds_create_reader(subscriber, table_topic, tables, NULL), "reader");
  dds_delete_qos(commands);
  dds_delete_qos(statuses);
  dds_delete_qos(tables);

  /* Woken whenever either reader holds samples. */
  dds_entity_t waitset = checked(dds_create_waitset(participant), "waitset");
  dds_waitset_attach(waitset, checked(dds_create_readcondition(status_reader, DDS_ANY_STATE), "condition"), 0);
  dds_waitset_attach(waitset, checked(dds_create_readcondition(table_reader, DDS_ANY_STATE), "condition"), 0);

  /* The instruction as a sample of our own, freed with everything it owns at the end. */
  char request_id[37];
  new_request_id(request_id);
  saycan_msg_dds__Instruction_* instruction = saycan_msg_dds__Instruction___alloc();
  instruction->request_id = dds_string_dup(request_id);
  instruction->robot_id = dds_string_dup(robot_id);
  instruction->text = dds_string_dup(argv[optind]);
  instruction->mode = dds_string_dup("");
  instruction->step_limit = 0;

  /* A volatile sample reaches only the readers matched when it is written: wait for one. */
  dds_publication_matched_status_t matched = {0};
  for (int waited = 0; matched.current_count == 0; waited += 50) {
    if (waited >= 10000) {
      fprintf(stderr, "saycan_client: no saycan service found within 10 s\n");
      return 2;
    }
    dds_sleepfor(DDS_MSECS(50));
    dds_get_publication_matched_status(writer, &matched);
  }
  dds_write(writer, instruction);
  printf("request %s: \"%s\" to robot %s\n", request_id, argv[optind], robot_id);

  int exit_code = -1;
  bool answered = false;
  dds_time_t sent = dds_time();
  while (exit_code < 0) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(500));
    /* The service runs a request id once: sending it again until it answers is safe. */
    if (!answered && dds_time() - sent > DDS_MSECS(500)) {
      if (dds_time() - sent > DDS_SECS(10)) {
        fprintf(stderr, "saycan_client: the service of robot %s did not answer\n", robot_id);
        return 2;
      }
      dds_write(writer, instruction);
    }

    void* samples[16] = {NULL};
    dds_sample_info_t infos[16];
    int n = dds_take(table_reader, samples, infos, 16, 16); /* on loan from DDS */
    for (int i = 0; i < n; ++i) {
      const saycan_msg_dds__ScoreTable_* t = samples[i];
      if (!infos[i].valid_data || strcmp(t->request_id, request_id) != 0) continue;
      double best = 0.0;
      for (uint32_t r = 0; r < t->rows._length; ++r) {
        if (strcmp(t->rows._buffer[r].skill, t->chosen) == 0) best = t->rows._buffer[r].combined;
      }
      printf("step %d: %s (score %.3f of %u skills) %s%s\n", t->step, t->chosen, best, t->rows._length,
             t->ok ? "ok" : "failed: ", t->ok ? "" : t->reason);
    }
    if (n > 0) dds_return_loan(table_reader, samples, n);

    memset(samples, 0, sizeof samples);
    n = dds_take(status_reader, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      const saycan_msg_dds__Status_* s = samples[i];
      if (!infos[i].valid_data || strcmp(s->request_id, request_id) != 0 || strcmp(s->robot_id, robot_id) != 0)
        continue;
      answered = true;
      if (strcmp(s->state, "ACCEPTED") == 0 || strcmp(s->state, "RUNNING") == 0) continue;
      printf("%s: %s\n", s->state, s->message);
      exit_code = strcmp(s->state, "SUCCEEDED") == 0 ? 0 : strcmp(s->state, "REJECTED") == 0 ? 2 : 1;
    }
    if (n > 0) dds_return_loan(status_reader, samples, n);
  }

  saycan_msg_dds__Instruction__free(instruction, DDS_FREE_ALL);
  dds_delete(participant); /* and every entity under it */
  return exit_code;
}
