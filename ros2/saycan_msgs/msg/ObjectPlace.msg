# Where one object is.
string object
string place        # a location, "drawer", "gripper", "user", "trash can"
