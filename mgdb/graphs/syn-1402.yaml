id: syn-1402
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18354850825307692, volume: 0.0979498861047836, height: 0.8455037187288706}
- {id: 1, label: LEG_B, length: 0.2275973359318843, volume: 0.22752244405734962, height: 0.23505301612759505}
- {id: 2, label: BODY, length: 0.08900373765834498, volume: 0.22658448345169505, height: 0.5806726266496381}
- {id: 3, label: HEAD, length: 0.06903848131929811, volume: 0.11134932332842021, height: 0.7750410509031198}
- {id: 4, label: LEG_A, length: 0.2472634285843187, volume: 0.24185984188664078, height: 0.22189614412651823}
- {id: 5, label: ARM_A, length: 0.1835485082530769, volume: 0.09473402117111082, height: 0.8455037187288706}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
