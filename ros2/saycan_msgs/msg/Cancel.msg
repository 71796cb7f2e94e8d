# /<robot>/saycan/cancel: stop a request, queued or running.
string request_id
