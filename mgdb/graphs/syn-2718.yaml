id: syn-2718
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.21432182895841448, volume: 0.17552811511378713,
  height: 0.44570267131242747}
- {id: 1, label: LOWBODY, length: 0.04952119588262634, volume: 0.04847433411572609,
  height: 0.6124661246612466}
- {id: 2, label: LOWBODY, length: 0.019326134182223162, volume: 0.0321461373609552,
  height: 0.5884146341463414}
- {id: 3, label: ARM_B, length: 0.11387597997080215, volume: 0.09184610674558628,
  height: 0.7276422764227641}
- {id: 4, label: BODY, length: 0.0353447793983246, volume: 0.02071639963261557, height: 0.7881097560975611}
- {id: 5, label: LOWBODY, length: 0.07038555142356093, volume: 0.08980508215123992,
  height: 0.6837398373983739}
- {id: 6, label: LEG_A, length: 0.29141038870359554, volume: 0.274619859169303, height: 0.2822616407982261}
- {id: 7, label: HEAD_BODY_UPARMS, length: 0.09520000219597212, volume: 0.18369221349117257,
  height: 0.8956639566395664}
- {id: 8, label: ARM_A, length: 0.11061413928448059, volume: 0.08317175221961425,
  height: 0.7280487804878047}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
