# The viewer test drives the robot from the page (and stops the launch when done); this only
# watches for a fall.
duration: 150
min_base_height: 0.55
max_other_contacts: 0
events: []
