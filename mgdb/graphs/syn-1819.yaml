id: syn-1819
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1621294738942581, volume: 0.10598561957232233, height: 0.7091836734693878}
- {id: 1, label: LEG_B, length: 0.24605184014555007, volume: 0.25044355215239517,
  height: 0.4043088694251485}
- {id: 2, label: BODY, length: 0.09656047696734317, volume: 0.19656363806144364, height: 0.675833969951617}
- {id: 3, label: HEAD, length: 0.0833169790639763, volume: 0.130637781305444, height: 0.9017857142857142}
- {id: 4, label: ARM_A, length: 0.15937931784975645, volume: 0.09468671211130823,
  height: 0.6859925788497215}
- {id: 5, label: LEG_A, length: 0.2525619120791159, volume: 0.22168269679708652, height: 0.25117059810937364}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
