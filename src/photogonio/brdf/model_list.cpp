#include "photogonio/brdf/model_list.h"

#include "photogonio/brdf/registry.h"

namespace photogonio::brdf {

nlohmann::json model_list_json() {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& info : registered_models()) {
    nlohmann::json m{{"name", info.name}, {"summary", info.summary}, {"params", nlohmann::json::array()}};
    if (info.name != "merl") {
      nlohmann::json d{{"model", info.name}};
      if (info.name == "phong-colour") d["body_colour"] = {1.0, 1.0, 1.0};
      const auto model = make_model(d, info.name);
      for (const auto& s : model->param_specs())
        m["params"].push_back({{"name", s.name},
                               {"meaning", s.meaning},
                               {"unit", s.unit},
                               {"lower", s.lower},
                               {"upper", s.upper},
                               {"default", s.default_value},
                               {"scale", param_scale_name(s.scale)},
                               {"per_channel_by_default", s.per_channel}});
      m["reciprocal_by_construction"] = model->reciprocal_by_construction();
    }
    list.push_back(m);
  }
  return list;
}

}  // namespace photogonio::brdf
