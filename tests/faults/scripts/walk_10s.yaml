# Walk 4 steps forward twice (the fault test kills a process mid-walk); a fall fails the run.
duration: 13
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: walk-forward}
  - {t: 7.0, operator: walk-forward}
