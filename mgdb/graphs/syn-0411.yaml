id: syn-0411
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18213075138676485, volume: 0.08305007931112621,
  height: 0.8660037878787878}
- {id: 1, label: BODY, length: 0.012425300340202556, volume: 0.015069113981418537,
  height: 0.765625}
- {id: 2, label: HEAD, length: 0.07927514811648367, volume: 0.11488783140720597, height: 0.8906249999999999}
- {id: 3, label: LOWBODY, length: 0.08002886896953623, volume: 0.2058690233401314,
  height: 0.6328125}
- {id: 4, label: LEG_B, length: 0.2250847402926464, volume: 0.2489236347156129, height: 0.2574013157894736}
- {id: 5, label: ARM_A, length: 0.19413266988476482, volume: 0.09823249490142759,
  height: 0.8598214285714285}
- {id: 6, label: LEG_A, length: 0.22692252100960156, volume: 0.23396782234307725,
  height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
