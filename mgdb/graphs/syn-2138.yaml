id: syn-2138
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.12244388879682226, volume: 0.08514940462817344,
  height: 0.8241106719367589}
- {id: 1, label: LOWARM_A, length: 0.10068587892111744, volume: 0.029656257020894184,
  height: 0.8984651711924438}
- {id: 2, label: LEG_B, length: 0.2019939481926756, volume: 0.2399460795326893, height: 0.4045102184637068}
- {id: 3, label: ARM_A, length: 0.051574632179549176, volume: 0.07256796225567289,
  height: 0.8435655253837072}
- {id: 4, label: HEAD, length: 0.029546740001916295, volume: 0.0694974912004793, height: 0.9545454545454545}
- {id: 5, label: BODY, length: 0.0636321641435115, volume: 0.15007863401482813, height: 0.6751803751803751}
- {id: 6, label: ARM_A, length: 0.15924760861686463, volume: 0.10956339399385906,
  height: 0.8233384262796026}
- {id: 7, label: UNLABELED, length: 0.014288258274178215, volume: 0.0012731221448363664,
  height: 0.8629148629148629}
- {id: 8, label: LEG_A, length: 0.21855894069342513, volume: 0.24121920167752564,
  height: 0.28581048581048574}
- {id: 9, label: UNLABELED, length: 0.02065534646376555, volume: 0.00044933722758930576,
  height: 0.8625541125541124}
- {id: 10, label: UNLABELED, length: 0.01737259371617409, volume: 0.0005991163034524077,
  height: 0.8863636363636364}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [0, 6]
- [0, 7]
- [0, 10]
- [1, 3]
- [1, 4]
- [1, 7]
- [1, 10]
- [2, 5]
- [2, 8]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 8]
- [7, 9]
- [7, 10]
