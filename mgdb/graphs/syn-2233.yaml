id: syn-2233
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16511858315692998, volume: 0.10473252576931757,
  height: 0.7671614100185529}
- {id: 1, label: LEG_B, length: 0.24917049049396453, volume: 0.24497780452938078,
  height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.07311497081587288, volume: 0.1878714919870589, height: 0.6696428571428571}
- {id: 3, label: HEAD, length: 0.09512820301247038, volume: 0.12421939658415469, height: 0.901154401154401}
- {id: 4, label: LEG_A, length: 0.24917049049396453, volume: 0.23376721089459032,
  height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.16829726202679765, volume: 0.10443157023549769,
  height: 0.7662337662337663}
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
