# /<robot>/saycan/world: the symbolic state of the robot's world, after every step.
string robot_at     # a location, "" when between locations
string holding      # an object, "" for nothing
float64 base_x      # where the base stands: m, m, rad in the scene's frame
float64 base_y
float64 base_theta
DrawerState[] drawers
ObjectPlace[] objects
