#include "server/jobs/campaign_service.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"
#include "server/jobs/storage_full.h"

namespace locomod::http {

namespace {
void no_campaign(httplib::Response& res, const std::string& id) { error(res, 404, "no campaign '" + id + "'"); }
}  // namespace

void add_campaign_routes(httplib::Server& s, CampaignService& campaigns) {
  s.Post("/campaigns", [&campaigns](const httplib::Request& req, httplib::Response& res,
                                    const httplib::ContentReader& read) {
    const std::optional<nlohmann::json> body = read_json_body(req, read, res);
    if (!body) return;
    try {
      reply(res, 201, {{"id", campaigns.submit(*body)}});
    } catch (const JobError& e) {
      reply(res, 400, {{"error", "invalid campaign"}, {"problems", e.problems()}});
    } catch (const StorageFull&) {
      error(res, 507, kStorageFullAnswer);
    }
  });
  s.Get("/campaigns", [&campaigns](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, {{"campaigns", campaigns.list()}});
  });
  s.Get("/campaigns/([^/]+)", [&campaigns](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "campaign");
    if (!id) return;
    const auto status = campaigns.status(*id);
    if (!status) return no_campaign(res, *id);
    reply(res, 200, *status);
  });
  s.Post("/campaigns/([^/]+)/cancel", [&campaigns](const httplib::Request& req, httplib::Response& res,
                                                  const httplib::ContentReader& read) {
    if (!read_body(req, read, res)) return;
    const auto id = path_id(req, res, "campaign");
    if (!id) return;
    if (!campaigns.cancel(*id)) return no_campaign(res, *id);
    reply(res, 200, *campaigns.status(*id));
  });
  s.Delete("/campaigns/([^/]+)", [&campaigns](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "campaign");
    if (!id) return;
    if (!campaigns.remove(*id)) return no_campaign(res, *id);
    reply(res, 200, {{"deleted", *id}});
  });
}

}  // namespace locomod::http
