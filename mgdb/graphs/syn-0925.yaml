id: syn-0925
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.16657008635099965, volume: 0.17148814177743027,
  height: 0.7812858783008035}
- {id: 1, label: LEG_B, length: 0.23475842216608173, volume: 0.18486664929198157,
  height: 0.2716903288435869}
- {id: 2, label: LOWARM_A, length: 0.01521589309899226, volume: 0.014334115194162103,
  height: 0.6401326699834162}
- {id: 3, label: HEAD, length: 0.0584081338116764, volume: 0.11154547823820692, height: 0.9386401326699835}
- {id: 4, label: BODY, length: 0.0872307182971721, volume: 0.13143949265919552, height: 0.7547974413646055}
- {id: 5, label: LOWBODY, length: 0.01567476650582718, volume: 0.015984710277126224,
  height: 0.5970149253731343}
- {id: 6, label: ARM_A, length: 0.18864730277133732, volume: 0.187212231778299, height: 0.8023217247097846}
- {id: 7, label: LEG_A, length: 0.23349467699791332, volume: 0.18312918078359827,
  height: 0.28370965684398514}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
