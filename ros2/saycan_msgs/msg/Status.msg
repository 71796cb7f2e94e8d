# /<robot>/saycan/status: where a request stands. Every request ends in exactly one final state.
string request_id
string state        # "ACCEPTED", "RUNNING", then one final: "SUCCEEDED", "FAILED", "REJECTED", "CANCELED"
int32 step          # steps executed so far
string message      # why it was rejected, failed or canceled; the result otherwise
string instruction  # the request's text, so that a status alone is readable
