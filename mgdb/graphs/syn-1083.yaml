id: syn-1083
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1813724798262015, volume: 0.10517105608539679, height: 0.83174075612796}
- {id: 1, label: HEAD, length: 0.07588008941338534, volume: 0.12354536704873566, height: 0.7702811244979921}
- {id: 2, label: LEG_B, length: 0.23339976976274643, volume: 0.23597865080059496,
  height: 0.22432587492828446}
- {id: 3, label: BODY, length: 0.08468720053809915, volume: 0.2101671187330475, height: 0.5669737774627923}
- {id: 4, label: LEG_A, length: 0.22903471294994518, volume: 0.2192667774958439, height: 0.23493975903614459}
- {id: 5, label: ARM_A, length: 0.16756416449562056, volume: 0.10534604952314287,
  height: 0.6348470806302132}
- {id: 6, label: UNLABELED, length: 0.028061583014001922, volume: 0.0005249803132382535,
  height: 0.5084337349397591}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
