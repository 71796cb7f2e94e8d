# Whether one drawer is open.
string drawer
bool open
