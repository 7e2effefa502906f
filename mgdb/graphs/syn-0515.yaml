id: syn-0515
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19055317110860115, volume: 0.10539874551971325,
  height: 0.689516129032258}
- {id: 1, label: BODY, length: 0.07960576616779434, volume: 0.1916442652329749, height: 0.6260416666666666}
- {id: 2, label: HEAD, length: 0.08888594449459478, volume: 0.12231182795698924, height: 0.8818359374999999}
- {id: 3, label: LEG_B, length: 0.2261058124732269, volume: 0.24619175627240142, height: 0.2574013157894736}
- {id: 4, label: ARM_A, length: 0.19012786864121412, volume: 0.10293458781362007,
  height: 0.6915322580645161}
- {id: 5, label: LEG_A, length: 0.22472143711456874, volume: 0.23151881720430106,
  height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
