id: syn-4215
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.1980953166469597, volume: 0.10672201392608463, height: 0.6355481727574751}
- {id: 1, label: HEAD, length: 0.07706175401188245, volume: 0.12038028923406534, height: 0.8348837209302324}
- {id: 2, label: BODY, length: 0.09224166028684858, volume: 0.23299410819496516, height: 0.9573643410852712}
- {id: 3, label: ARM_B, length: 0.1665748963116287, volume: 0.10002678093197644, height: 0.5562640660165042}
- {id: 4, label: LEG_A, length: 0.24005643477706404, volume: 0.2477236207820032, height: 0.811046511627907}
- {id: 5, label: LEG_B, length: 0.22596993796561649, volume: 0.1921531869309052, height: 0.48837209302325585}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
