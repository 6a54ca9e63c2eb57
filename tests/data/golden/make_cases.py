# Writes cases.json: the requests of the golden corpus (tests/server/golden_e2e_test.cpp).
# The responses are recorded by running that test with CSPACE_GOLDEN_RECORD=1.
import json
import os
D=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..') + '/'
def load(n): return json.load(open(D+n))
hexsq=load('minkowski2d_hexagon_square.json')
l_box=load('cspace2d_l_and_box.json')
cube_oct=load('minkowski3d_cube_octahedron.json')
boxes3=load('cspace3d_boxes.json')
plan3=load('plan3d_wall.json')
sq=lambda x0,y0,x1,y1: {"outer":[[x0,y0],[x1,y0],[x1,y1],[x0,y1]]}
robot2={"outer":[[-0.25,-0.25],[0.25,-0.25],[0.25,0.25],[-0.25,0.25]]}
cube=lambda a,b: {"vertices":[[x,y,z] for x in (a,b) for y in (a,b) for z in (a,b)]}
plan2={"obstacles":[sq(4,-3,5,3)],"robot":robot2,"start":[0,0],"goal":[9,0],
       "bounds":{"min":[-1,-5],"max":[10,5]},"resolution":0.25}
cases=[]
def case(name, method, path, body=None, raw=None, headers=None, setup=None, server_args=None, mask=None):
    r={"method":method,"path":path}
    if body is not None: r["body"]=body
    if raw is not None: r["raw"]=raw
    if headers: r["headers"]=headers
    c={"name":name,"request":r}
    if setup: c["setup"]=setup
    if server_args: c["server_args"]=server_args
    if mask: c["mask"]=mask
    cases.append(c)
# fixed routes
case("health","GET","/v1/health")
case("health_post_405","POST","/v1/health",raw="{}")
case("version","GET","/v1/version")
case("unknown_404","GET","/v1/nope")
case("index_html","GET","/")
case("index_post_405","POST","/",raw="")
case("minkowski2d_hexagon_square","POST","/v1/minkowski/2d",hexsq)
case("minkowski2d_reflect","POST","/v1/minkowski/2d",dict(hexsq,reflect_b=True))
case("minkowski2d_nonconvex","POST","/v1/minkowski/2d",{"a":l_box["obstacles"][0],"b":l_box["obstacles"][1]})
case("minkowski2d_malformed","POST","/v1/minkowski/2d",raw='{"a": [')
case("minkowski2d_missing_b","POST","/v1/minkowski/2d",{"a":hexsq["a"]})
case("minkowski2d_unknown_field","POST","/v1/minkowski/2d",dict(hexsq,c=1))
case("minkowski2d_bowtie","POST","/v1/minkowski/2d",{"a":{"outer":[[0,0],[1,1],[1,0],[0,1]]},"b":hexsq["b"]})
case("minkowski2d_format_query","POST","/v1/minkowski/2d?format=obj",hexsq)
case("minkowski2d_get_405","GET","/v1/minkowski/2d")
case("cspace2d_l_and_box","POST","/v1/cspace/2d",l_box)
case("cspace2d_bad_reference","POST","/v1/cspace/2d",dict(l_box,reference=[0]))
case("cspace2d_far_reference","POST","/v1/cspace/2d",dict(l_box,reference=[1e16,0]))
case("cspace2d_obstacles_not_array","POST","/v1/cspace/2d",dict(l_box,obstacles={}))
case("plan2d_astar","POST","/v1/plan/2d",plan2)
rod=sq(-0.5,-0.05,0.5,0.05)
case("cspacese2_rod","POST","/v1/cspace/se2",{"obstacles":[sq(-1,-1,11,0)],"robot":rod,"headings":4,"tolerance":0.01})
case("planse2_rod_corner","POST","/v1/plan/se2",{"obstacles":[sq(-1,-1,11,0),sq(-1,1,9,11),sq(10,0,11,11)],"robot":rod,
     "headings":16,"tolerance":0.01,"start":[2,0.5,0],"goal":[9.5,8,1.5707963267948966],
     "bounds":{"min":[-1,-1],"max":[11,11]},"resolution":0.25,"search":"any_angle"})
# A ROS map: a 12 x 12 PGM (an L corridor 4 cells wide) at 0.5 m, turned by 0.3 rad.
import base64
l_rows=["@@@@@@@@@@@@"]+["@..........@"]*4+["@@@@@@@....@"]*6+["@@@@@@@@@@@@"]
l_pgm=b"P5\n12 12\n255\n"+bytes(0 if ch=="@" else 254 for r in l_rows for ch in r)
l_yaml="image: l.pgm\nresolution: 0.5\norigin: [-3, -3, 0.3]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
case("planse2_ros_map","POST","/v1/plan/se2",{"map":{"yaml":l_yaml,"pgm":base64.b64encode(l_pgm).decode()},
     "robot":sq(-0.4,-0.1,0.4,0.1),"headings":16,"start":[-2.291,1.982,0.3],"goal":[0.711,0.399,1.8707963267948966]})
case("plan2d_any_angle","POST","/v1/plan/2d",dict(plan2,search="any_angle"))
case("plan2d_blocked_start","POST","/v1/plan/2d",dict(plan2,start=[4.5,0]))
case("plan2d_bad_search","POST","/v1/plan/2d",dict(plan2,search="dijkstra"))
case("plan2d_too_many_cells","POST","/v1/plan/2d",dict(plan2,resolution=1e-6))
case("plan2d_exact","POST","/v1/plan/2d",dict({k:plan2[k] for k in plan2 if k!="resolution"},search="exact"))
case("plan2d_unrefined","POST","/v1/plan/2d",dict(plan2,refine=False))
case("plan2d_bad_refine","POST","/v1/plan/2d",dict(plan2,refine="yes"))
# A door of 0.01 in a wall, at resolution 0.25: the grid finds nothing, the exact retry the door.
door2=dict(plan2,obstacles=[sq(4,-6,5,-0.255),sq(4,0.255,5,6)])
case("plan2d_narrow_door_retried","POST","/v1/plan/2d",door2)
case("plan2d_narrow_door_unrefined","POST","/v1/plan/2d",dict(door2,refine=False))
# The goal in a courtyard: a hole of the C-obstacle encloses it, a proof without a search.
ring=lambda x0,y0,x1,y1,t: {"outer":[[x0,y0],[x1,y0],[x1,y1],[x0,y1]],"holes":[[[x0+t,y0+t],[x0+t,y1-t],[x1-t,y1-t],[x1-t,y0+t]]]}
case("plan2d_enclosed_goal","POST","/v1/plan/2d",dict(plan2,obstacles=[ring(6,-3,10,3,1)],goal=[8,0]))
case("plan2d_closed_wall_exact","POST","/v1/plan/2d",dict(door2,obstacles=[sq(4,-6,5,6)],search="exact"))
case("plan2d_grid","POST","/v1/plan/2d",{"grid":{"width":6,"height":4,"rows":["......","..@@..","..@@..","......"]},
     "start":[0,1],"goal":[5,2]})
case("plan2d_grid_exact","POST","/v1/plan/2d",{"grid":{"width":6,"height":4,"rows":["......","..@@..","..@@..","......"]},"start":[0,0],"goal":[5,3],"search":"exact"})
case("plan2d_grid_refine_sealed","POST","/v1/plan/2d",{"grid":{"width":5,"height":5,"rows":[".....","..@..",".@.@.","..@..","....."]},"start":[2,2],"goal":[0,0],"search":"any_angle","refine":True})
case("plan2d_grid_bad_row","POST","/v1/plan/2d",{"grid":{"width":6,"height":4,"rows":["......","..@@..","..@x..","......"]},
     "start":[0,1],"goal":[5,2]})
case("minkowski3d_cube_octahedron","POST","/v1/minkowski/3d",cube_oct)
case("minkowski3d_obj_query","POST","/v1/minkowski/3d?format=obj",cube_oct)
case("minkowski3d_obj_body","POST","/v1/minkowski/3d",dict(cube_oct,format="obj"))
case("minkowski3d_bad_format","POST","/v1/minkowski/3d",dict(cube_oct,format="stl"))
case("minkowski3d_flat","POST","/v1/minkowski/3d",{"a":{"vertices":[[0,0,0],[1,0,0],[0,1,0],[1,1,0]]},"b":cube_oct["b"]})
case("cspace3d_boxes","POST","/v1/cspace/3d",boxes3)
case("cspace3d_obj","POST","/v1/cspace/3d?format=obj",boxes3)
case("cspace3d_far_reference","POST","/v1/cspace/3d",dict(boxes3,reference=[0,0,1e16]))
case("plan3d_wall","POST","/v1/plan3d" if False else "/v1/plan/3d",plan3)
case("plan3d_any_angle","POST","/v1/plan/3d",dict(plan3,search="any_angle"))
case("plan3d_obj_refused","POST","/v1/plan/3d?format=obj",plan3)
# scenes
scene2={"name":"golden 2d","dimension":2,"obstacles":[sq(4,-3,5,3),l_box["obstacles"][1]]}
scene3={"name":"golden 3d","dimension":3,"obstacles":plan3["obstacles"]}
mk2={"method":"POST","path":"/v1/scenes","body":scene2}
mk3={"method":"POST","path":"/v1/scenes","body":scene3}
case("scenes_create","POST","/v1/scenes",scene2)
case("scenes_create_bad_dimension","POST","/v1/scenes",dict(scene2,dimension=4))
case("scenes_create_invalid_polygon","POST","/v1/scenes",dict(scene2,obstacles=[{"outer":[[0,0],[1,1],[1,0],[0,1]]}]))
case("scenes_list","GET","/v1/scenes?limit=10",setup=[mk2,mk3])
case("scenes_list_bad_limit","GET","/v1/scenes?limit=0")
case("scenes_delete_405","DELETE","/v1/scenes")
case("scene_get","GET","/v1/scenes/{scene}",setup=[mk2])
case("scene_get_missing","GET","/v1/scenes/0000000000000000")
case("scene_put","PUT","/v1/scenes/{scene}",dict(scene2,name="renamed"),setup=[mk2])
case("scene_delete","DELETE","/v1/scenes/{scene}",setup=[mk2])
case("scene_patch_405","PATCH","/v1/scenes/{scene}",raw="{}",setup=[mk2])
case("scene_cspace_2d","POST","/v1/scenes/{scene}/cspace",{"robot":robot2},setup=[mk2])
case("scene_cspace_2d_hit","POST","/v1/scenes/{scene}/cspace",{"robot":robot2},setup=[mk2,{"method":"POST","path":"/v1/scenes/{scene}/cspace","body":{"robot":robot2}}])
case("scene_cspace_3d","POST","/v1/scenes/{scene}/cspace",{"robot":plan3["robot"]},setup=[mk3])
case("scene_plan_2d","POST","/v1/scenes/{scene}/plan",{k:plan2[k] for k in ["robot","start","goal","bounds","resolution"]},setup=[mk2])
case("scene_plan_2d_exact","POST","/v1/scenes/{scene}/plan",dict({k:plan2[k] for k in ["robot","start","goal","bounds"]},search="exact"),setup=[mk2])
case("scene_plan_3d","POST","/v1/scenes/{scene}/plan",{k:plan3[k] for k in plan3 if k!="obstacles"},setup=[mk3])
case("scene_query_2d","POST","/v1/scenes/{scene}/query",{"robot":robot2,"points":[[0,0],[4.5,0],[7,1.5],[6.2,1.5]]},setup=[mk2])
case("scene_query_3d","POST","/v1/scenes/{scene}/query",{"robot":plan3["robot"],"points":[[0,0,0],[-5,0,0]]},setup=[mk3])
case("scene_query_bad_point","POST","/v1/scenes/{scene}/query",{"robot":robot2,"points":[[0]]},setup=[mk2])
case("scene_query_get_405","GET","/v1/scenes/{scene}/query",setup=[mk2])
case("scene_render","GET","/v1/scenes/{scene}/render.svg?robot=%7B%22outer%22%3A%5B%5B-0.25%2C-0.25%5D%2C%5B0.25%2C-0.25%5D%2C%5B0.25%2C0.25%5D%2C%5B-0.25%2C0.25%5D%5D%7D&path=%5B%5B0%2C0%5D%2C%5B9%2C0%5D%5D",setup=[mk2])
case("scene_render_plain","GET","/v1/scenes/{scene}/render.svg",setup=[mk2])
case("scene_render_3d","GET","/v1/scenes/{scene}/render.svg",setup=[mk3])
case("scene_unknown_action","POST","/v1/scenes/{scene}/frobnicate",raw="{}",setup=[mk2])
case("scenes_create_unauthorized","POST","/v1/scenes",scene2,server_args=["--token","s3cret"])
case("scenes_create_authorized","POST","/v1/scenes",scene2,headers={"Authorization":"Bearer s3cret"},server_args=["--token","s3cret"])
case("metrics","GET","/metrics",setup=[{"method":"GET","path":"/v1/health"},{"method":"POST","path":"/v1/minkowski/2d","body":hexsq},mk2,
     {"method":"POST","path":"/v1/scenes/{scene}/query","body":{"robot":robot2,"points":[[0,0]]}},{"method":"GET","path":"/v1/nope","status":404}],
     mask=[["(_bucket\\{route=\"[^\"]*\",le=\"[^\"]*\"\\}) [0-9]+","$1 N"],["(_sum\\{route=\"[^\"]*\"\\}) [0-9.e+-]+","$1 S"],["(cspace_cache_bytes) [0-9]+","$1 B"],["(cspace_admission_[a-z_]+) [0-9]+","$1 A"]])
json.dump(cases, open(D+'golden/cases.json','w'), indent=1)
print(len(cases))
