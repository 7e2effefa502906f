id: syn-2667
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.26486344627078423, volume: 0.25775630703166935,
  height: 0.25511458107424273}
- {id: 1, label: LOWBODY, length: 0.07729782489389317, volume: 0.18937198067632854,
  height: 0.6547216587784539}
- {id: 2, label: ARM_B, length: 0.17167270312738744, volume: 0.10091250670960818,
  height: 0.8492975734355045}
- {id: 3, label: LEG_A, length: 0.22719032767891612, volume: 0.24465915190552873,
  height: 0.4327056329991031}
- {id: 4, label: BODY, length: 0.015159592632274397, volume: 0.010091250670960818,
  height: 0.7598978288633461}
- {id: 5, label: HEAD, length: 0.0719841317598718, volume: 0.10842726784755773, height: 0.861558109833972}
- {id: 6, label: ARM_A, length: 0.17183197363687275, volume: 0.08878153515834676,
  height: 0.7054916985951469}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
