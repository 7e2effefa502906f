id: syn-3860
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 570
nodes:
- {id: 0, label: BODY_LEGS, length: 0.15204234645492526, volume: 0.40609469003400467,
  height: 0.6647773692810458}
- {id: 1, label: LEG_A, length: 0.1719026336419177, volume: 0.13784985613392622, height: 0.3137254901960785}
- {id: 2, label: LEG_A, length: 0.06937529434769295, volume: 0.027726916034527857,
  height: 0.053921568627451004}
- {id: 3, label: LEG_B, length: 0.09985300924827652, volume: 0.06539366989275439,
  height: 0.286764705882353}
- {id: 4, label: LEG_A, length: 0.02646187307692935, volume: 0.03230447292702066,
  height: 0.45784313725490206}
- {id: 5, label: LEG_B, length: 0.03231308919445691, volume: 0.01896416426889877,
  height: 0.3897058823529411}
- {id: 6, label: ARM_A, length: 0.20308389811092356, volume: 0.11391577295317812,
  height: 0.7256016042780751}
- {id: 7, label: ARM_B, length: 0.15718380656413375, volume: 0.08370389746272561,
  height: 0.7588507625272333}
- {id: 8, label: HEAD, length: 0.08778404936074397, volume: 0.11404656029296363, height: 0.9110294117647059}
edges:
- [0, 1]
- [0, 4]
- [0, 6]
- [0, 7]
- [0, 8]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
