# /<robot>/saycan/owner: the service that serves the robot, announced when it starts serving.
string host         # the host name of the machine it runs on
int32 pid           # its process id there
int64 started_ns    # when it announced itself: ns since 1970 (UTC)
