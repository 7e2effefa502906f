id: syn-0437
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.1647189428273768, volume: 0.10409445407279029, height: 0.15053763440860216}
- {id: 1, label: LEG_A, length: 0.059734148209194864, volume: 0.12489168110918543,
  height: 0.3750407298794396}
- {id: 2, label: LEG_B, length: 0.03801136299373289, volume: 0.011373483535528596,
  height: 0.29032258064516125}
- {id: 3, label: ARM_B, length: 0.17048676681287647, volume: 0.1136265164644714, height: 0.506353861192571}
- {id: 4, label: HEAD, length: 0.09350355932277728, volume: 0.12229202772963604, height: 0.7200318598168061}
- {id: 5, label: LOWBODY, length: 0.08281260554963192, volume: 0.23071923743500866,
  height: 0.5051655070630402}
- {id: 6, label: BODY, length: 0.02133066021638157, volume: 0.030220970537261697,
  height: 0.6129032258064516}
- {id: 7, label: LOWARM_A, length: 0.09829397376614163, volume: 0.01841421143847487,
  height: 0.8974910394265233}
- {id: 8, label: ARM_A, length: 0.0789390032391874, volume: 0.05686741767764297, height: 0.7099163679808841}
- {id: 9, label: LEG_A, length: 0.19216897706269917, volume: 0.1875, height: 0.20448488190423675}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 9]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 9]
- [6, 8]
- [7, 8]
