# One skill the robot has.
string text
string family       # "find", "go to", "pick", "put down", "drawer", "done", ...
string origin       # "built-in", or the plugin or manifest file it came from
