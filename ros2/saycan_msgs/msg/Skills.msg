# /<robot>/saycan/skills: every skill the robot has.
Skill[] skills
