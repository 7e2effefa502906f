id: syn-3110
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.19056741045175998, volume: 0.17951825480987732,
  height: 0.45840504876649457}
- {id: 1, label: ARM_B, length: 0.19196490270405955, volume: 0.1508104832601121, height: 0.7456110154905337}
- {id: 2, label: LOWARM_A, length: 0.023080247233804637, volume: 0.029162248144220575,
  height: 0.5742971887550201}
- {id: 3, label: BODY, length: 0.07382115023639248, volume: 0.1444478109377367, height: 0.6869832270257502}
- {id: 4, label: HEAD, length: 0.0750972963826628, volume: 0.11490683229813665, height: 0.9029057406094968}
- {id: 5, label: ARM_A, length: 0.204451752732287, volume: 0.16330858960763522, height: 0.7315578101881213}
- {id: 6, label: LEG_A, length: 0.24101724025903348, volume: 0.2178457809422815, height: 0.26786390846404484}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
