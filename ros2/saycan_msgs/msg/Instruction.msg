# /<robot>/saycan/instruction: a request to plan and execute, for the robot the namespace names.
string request_id   # 1 to 64 printable ASCII characters, a UUID by convention; a resend runs once
string text         # at most 1000 bytes of UTF-8
string mode         # "saycan", "no-affordance", "affordance-only"; "" is the service's
int32 step_limit    # 1..100, 0 for the service's default
