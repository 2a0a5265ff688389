# The hand-handle test drives the arm from the page (and stops the launch when done).
duration: 120
events: []
