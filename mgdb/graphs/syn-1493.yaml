id: syn-1493
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: LEG_B, length: 0.2265196930425338, volume: 0.19427890345649582, height: 0.2411542425283408}
- {id: 1, label: ARM_B, length: 0.1889746653963267, volume: 0.15070851542842006, height: 0.6864125932062964}
- {id: 2, label: UNLABELED, length: 0.009948623263043705, volume: 0.006489206727585749,
  height: 0.5023474178403755}
- {id: 3, label: BODY, length: 0.08124077035878978, volume: 0.18699509998675673, height: 0.6275430359937402}
- {id: 4, label: HEAD, length: 0.07863020513003839, volume: 0.11071381274003443, height: 0.8864954432477217}
- {id: 5, label: LOWBODY, length: 0.015776391843594233, volume: 0.022116275989935107,
  height: 0.4964788732394367}
- {id: 6, label: ARM_A, length: 0.18616357181396934, volume: 0.14421930870083433,
  height: 0.6918480580452412}
- {id: 7, label: LEG_A, length: 0.21274607915170396, volume: 0.18447887696993776,
  height: 0.2700103057368602}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
