#include "server/jobs/campaign_service.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"
#include "server/jobs/work_routes.h"

namespace locomod::http {

void add_campaign_routes(httplib::Server& s, CampaignService& campaigns) {
  add_submit_route(s, "/campaigns", "campaign", [&campaigns](const nlohmann::json& body) { return campaigns.submit(body); });
  add_work_routes(s, "/campaigns", IdKind::campaign,
                  {campaign_list_schema(), [&campaigns](const ListQuery& q) { return campaigns.list(q); },
                   [&campaigns](const std::string& id) { return campaigns.status(id); },
                   [&campaigns](const std::string& id) { return campaigns.cancel(id); },
                   [&campaigns](const std::string& id) { return campaigns.remove(id); }});
}

}  // namespace locomod::http
