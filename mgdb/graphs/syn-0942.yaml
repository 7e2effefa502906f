id: syn-0942
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.019526382269710135, volume: 0.0011645614978052492,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.019113732359134723, volume: 0.0009853981904505954,
  height: 0.5743243243243243}
- {id: 2, label: ARM_B, length: 0.15656117700133246, volume: 0.10767714772014689,
  height: 0.7432432432432433}
- {id: 3, label: BODY, length: 0.07272244226299984, volume: 0.1580220370868046, height: 0.6765765765765764}
- {id: 4, label: LEG_B, length: 0.2394443386751446, volume: 0.2785989429364865, height: 0.29054054054054046}
- {id: 5, label: HEAD, length: 0.07980721011759287, volume: 0.12236853892322849, height: 0.897804054054054}
- {id: 6, label: LEG_A, length: 0.19632352483122567, volume: 0.22153542954402933,
  height: 0.4512802275960172}
- {id: 7, label: ARM_A, length: 0.14799787176906803, volume: 0.10552718803189105,
  height: 0.7545945945945947}
- {id: 8, label: UNLABELED, length: 0.018165513597313335, volume: 0.0009853981904505954,
  height: 0.6013513513513513}
- {id: 9, label: UNLABELED, length: 0.011697692487633457, volume: 0.0016124697661918836,
  height: 0.608108108108108}
- {id: 10, label: UNLABELED, length: 0.019526382269710135, volume: 0.000627071575741288,
  height: 0.5743243243243243}
- {id: 11, label: UNLABELED, length: 0.019113732359134723, volume: 0.0008958165367732686,
  height: 0.5743243243243243}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
- [9, 10]
- [9, 11]
- [10, 11]
