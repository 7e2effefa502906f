id: syn-1872
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_C, length: 0.30154623372677375, volume: 0.2023581025500411, height: 0.7990832696715049}
- {id: 1, label: LEG_B, length: 0.24025991942217956, volume: 0.22612192669774242,
  height: 0.4005359719645433}
- {id: 2, label: BODY, length: 0.05132592867436297, volume: 0.02924778356640161, height: 0.8441558441558442}
- {id: 3, label: LOWBODY, length: 0.08350139938756601, volume: 0.19925052554611095,
  height: 0.6885663356251591}
- {id: 4, label: HEAD, length: 0.0663401124031725, volume: 0.1059318161045608, height: 0.908225108225108}
- {id: 5, label: LEG_A, length: 0.2570264063859452, volume: 0.237089845535143, height: 0.25748917748917755}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
